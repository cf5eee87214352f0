#pragma once
// OptimizerRunner: CMA-ES (optimize::GaitOptimizer) in one background thread, so the GUI
// stays responsive while generations of roll-outs run. The GUI hands a copy of the start
// parameters in and reads progress through a snapshot that the worker replaces under a
// mutex after every generation; nothing mutable is shared otherwise (design.md, Threads).
//   pause():  the worker stops calling step() between generations until resume()
//   stop():   the worker ends after the generation it is in
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gui/run_state.h"
#include "model/robot_model.h"
#include "optimize/gait_optimizer.h"
#include "optimize/settings.h"
#include "rollout/setup.h"

namespace pronk::gui {

struct OptimizerSnapshot {
  RunState state = RunState::Idle;
  bool working = false;                    // the worker is inside a generation now
  std::uint64_t version = 0;               // grows with every update
  std::vector<std::string> free_names;
  // Every roll-out so far, in evaluation order (the points of Fig. 4).
  std::vector<double> costs;
  std::vector<bool> fell;
  std::vector<int> generation_of;
  std::vector<double> best_so_far;         // running minimum of `costs` (the line of Fig. 4)
  optimize::GenerationReport report;       // of the last generation
  int generations = 0;
  std::optional<rollout::Setup> best;      // the best candidate so far, as a full setup
  double best_cost = 0.0;
  std::string error;                       // why the run failed (state Failed)
};

class OptimizerRunner {
 public:
  explicit OptimizerRunner(const model::RobotModel& model) : model_(model) {}
  ~OptimizerRunner();
  OptimizerRunner(const OptimizerRunner&) = delete;
  OptimizerRunner& operator=(const OptimizerRunner&) = delete;

  // Starts a run from `start` (copied) on `threads` roll-out threads. A run still going is
  // stopped first (waiting for its generation). Throws the optimizer's errors
  // (optimize::ParamSpaceError, CmaesError, std::invalid_argument) for bad settings, with
  // no run started.
  void start(const rollout::Setup& start, const optimize::OptimizationSettings& settings, int threads);
  void pause();
  void resume();
  // Asks the worker to end after its current generation; returns at once.
  void stop();
  // stop() and waits for the worker.
  void join();

  bool active() const;  // running or paused
  OptimizerSnapshot snapshot() const;
  std::uint64_t version() const;

 private:
  void work(std::unique_ptr<optimize::GaitOptimizer> optimizer);
  void publish(const optimize::GaitOptimizer& optimizer, RunState state, const std::string& error);

  const model::RobotModel& model_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool pause_requested_ = false;
  bool stop_requested_ = false;
  OptimizerSnapshot snapshot_;
  std::thread worker_;
};

}  // namespace pronk::gui
