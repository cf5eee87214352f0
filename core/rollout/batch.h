#pragma once
// A batch of roll-outs, the unit of parallel work shared by the optimizer, the stress
// suite and a farm of processes (parallel/): every setup under every scenario, or one
// plain roll-out per setup. Each task is a pure function of its inputs and results are
// stored by task index, so who runs a task (which thread, which process) never changes
// a result.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <vector>

#include "rollout/scenario.h"

namespace pronk::rollout {

struct RolloutBatch {
  const model::RobotModel* model = nullptr;
  const std::vector<Setup>* setups = nullptr;
  // Null: one plain roll-out per setup (run_rollout, the optimizer's nominal cost).
  // Else task i is setup i / k under scenario i % k, k = scenarios->size().
  const std::vector<Scenario>* scenarios = nullptr;
  double seconds = 0.0;

  std::size_t size() const;
};

// What a caller running a batch in the background (the GUI's Stress button) may watch
// and stop it by. Neither changes the results or their order.
struct RunControl {
  // After each roll-out: how many are done of how many. Called one call at a time, with
  // `done` counting up.
  std::function<void(std::size_t done, std::size_t total)> progress;
  // Read before each roll-out starts: once stop is requested no further roll-out starts
  // (the running ones finish) and the run throws Cancelled, unless all were done already.
  std::stop_token stop;
};

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("the run was cancelled") {}
};

// Task i of the batch. A setup the controller rejects (a cross-field condition the
// parameter box cannot express) counts as a fall at t = 0 (rejected_setup_metrics).
ScenarioResult run_task(const RolloutBatch& batch, std::size_t i);

// The whole batch on this process's threads (oneTBB, <= 0: all cores), one task each.
std::vector<ScenarioResult> run_batch_locally(const RolloutBatch& batch, int threads, const RunControl& control = {});

// Runs batches elsewhere as well (parallel/farm.h: the ranks of an MPI job). run()
// returns what run_batch_locally would, bit for bit.
class BatchRunner {
 public:
  virtual ~BatchRunner() = default;
  virtual std::vector<ScenarioResult> run(const RolloutBatch& batch, const RunControl& control) = 0;
  // Who works, for a progress line: "3 ranks x 2 threads".
  virtual std::string describe() const = 0;
};

}  // namespace pronk::rollout
