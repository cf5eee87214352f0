#include "gui/optimizer_runner.h"

#include <algorithm>
#include <exception>

namespace pronk::gui {

OptimizerRunner::~OptimizerRunner() { join(); }

void OptimizerRunner::start(const rollout::Setup& start, const optimize::OptimizationSettings& settings,
                            int threads) {
  join();
  // Built here, on the caller's thread, so that bad settings throw to the GUI at once.
  auto optimizer = std::make_unique<optimize::GaitOptimizer>(model_, start, settings, threads);
  {
    std::lock_guard lock(mutex_);
    pause_requested_ = false;
    stop_requested_ = false;
    const std::uint64_t version = snapshot_.version + 1;
    snapshot_ = OptimizerSnapshot{};
    snapshot_.version = version;
    snapshot_.state = RunState::Running;
    snapshot_.free_names = optimizer->space().free_names();
    snapshot_.report.budget = settings.evaluations;
  }
  worker_ = std::thread([this, opt = std::move(optimizer)]() mutable { work(std::move(opt)); });
}

void OptimizerRunner::pause() {
  std::lock_guard lock(mutex_);
  if (snapshot_.state != RunState::Running) return;
  pause_requested_ = true;
  snapshot_.state = RunState::Paused;
  ++snapshot_.version;
}

void OptimizerRunner::resume() {
  {
    std::lock_guard lock(mutex_);
    if (snapshot_.state != RunState::Paused) return;
    pause_requested_ = false;
    snapshot_.state = RunState::Running;
    ++snapshot_.version;
  }
  wake_.notify_all();
}

void OptimizerRunner::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = true;
  }
  wake_.notify_all();
}

void OptimizerRunner::join() {
  stop();
  if (worker_.joinable()) worker_.join();
}

bool OptimizerRunner::active() const {
  std::lock_guard lock(mutex_);
  return snapshot_.state == RunState::Running || snapshot_.state == RunState::Paused;
}

OptimizerSnapshot OptimizerRunner::snapshot() const {
  std::lock_guard lock(mutex_);
  return snapshot_;
}

std::uint64_t OptimizerRunner::version() const {
  std::lock_guard lock(mutex_);
  return snapshot_.version;
}

void OptimizerRunner::work(std::unique_ptr<optimize::GaitOptimizer> optimizer) {
  try {
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [this] { return stop_requested_ || !pause_requested_; });
        if (stop_requested_) break;
        snapshot_.working = true;
        ++snapshot_.version;
      }
      optimizer->step();
      const bool done = optimizer->finished();
      publish(*optimizer, done ? RunState::Finished : RunState::Running, {});
      if (done) return;
    }
    publish(*optimizer, RunState::Stopped, {});
  } catch (const std::exception& e) {
    publish(*optimizer, RunState::Failed, e.what());
  }
}

void OptimizerRunner::publish(const optimize::GaitOptimizer& opt, RunState state, const std::string& error) {
  // The history only grows: the snapshot takes the new records. The best setup is built
  // before taking the lock, so the GUI thread never waits for it.
  const auto& history = opt.history();
  std::optional<rollout::Setup> best;
  if (opt.has_best()) best = opt.best_setup();
  std::lock_guard lock(mutex_);
  OptimizerSnapshot& s = snapshot_;
  for (std::size_t i = s.costs.size(); i < history.size(); ++i) {
    const double c = history[i].cost.total;
    s.costs.push_back(c);
    s.fell.push_back(history[i].fell);
    s.generation_of.push_back(history[i].generation);
    s.best_so_far.push_back(s.best_so_far.empty() ? c : std::min(s.best_so_far.back(), c));
  }
  s.report = opt.last_report();
  s.generations = s.report.generation;
  if (best) {
    s.best = std::move(best);
    s.best_cost = opt.best_cost();
  }
  // A pause asked for during the generation stays a pause.
  if (state == RunState::Running && pause_requested_) state = RunState::Paused;
  s.state = state;
  s.working = false;
  s.error = error;
  ++s.version;
}

}  // namespace pronk::gui
