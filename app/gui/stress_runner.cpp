#include "gui/stress_runner.h"

#include <exception>
#include <utility>

namespace pronk::gui {

void StressRunner::start(const rollout::Setup& setup, const rollout::StressOptions& options) {
  join();
  // On the caller's thread, so that bad options throw to the GUI at once.
  const std::size_t total = rollout::stress_suite(setup, options).size();
  {
    std::lock_guard lock(mutex_);
    const std::uint64_t version = snapshot_.version + 1;
    snapshot_ = StressSnapshot{};
    snapshot_.version = version;
    snapshot_.state = RunState::Running;
    snapshot_.total = total;
    snapshot_.setup = setup;
    snapshot_.options = options;
  }
  worker_ = std::jthread([this, setup, options](std::stop_token stop) { work(setup, options, stop); });
}

void StressRunner::cancel() {
  if (!worker_.joinable()) return;
  worker_.request_stop();
  std::lock_guard lock(mutex_);
  if (snapshot_.state != RunState::Running) return;
  snapshot_.cancelling = true;
  ++snapshot_.version;
}

void StressRunner::join() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

bool StressRunner::active() const {
  std::lock_guard lock(mutex_);
  return snapshot_.state == RunState::Running;
}

StressSnapshot StressRunner::snapshot() const {
  std::lock_guard lock(mutex_);
  return snapshot_;
}

std::uint64_t StressRunner::version() const {
  std::lock_guard lock(mutex_);
  return snapshot_.version;
}

void StressRunner::work(const rollout::Setup& setup, const rollout::StressOptions& options, std::stop_token stop) {
  rollout::RunControl control;
  control.stop = std::move(stop);
  control.progress = [this](std::size_t done, std::size_t) {
    std::lock_guard lock(mutex_);
    snapshot_.done = done;
    ++snapshot_.version;
  };
  try {
    finish(RunState::Finished, rollout::run_stress(model_, setup, options, control), {});
  } catch (const rollout::Cancelled&) {
    finish(RunState::Stopped, std::nullopt, {});
  } catch (const std::exception& e) {
    finish(RunState::Failed, std::nullopt, e.what());
  }
}

void StressRunner::finish(RunState state, std::optional<rollout::StressReport> report, const std::string& error) {
  std::lock_guard lock(mutex_);
  snapshot_.state = state;
  snapshot_.report = std::move(report);
  snapshot_.error = error;
  snapshot_.cancelling = false;
  ++snapshot_.version;
}

}  // namespace pronk::gui
