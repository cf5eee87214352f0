#pragma once
// Evaluator: the roll-outs of one generation in parallel (oneTBB), each in its own World,
// or on a rollout::BatchRunner (the ranks of an MPI job, parallel/farm.h). Results are
// stored by candidate index and each roll-out is a pure function of its setup, so they
// are identical for 1 or N threads and 1 or N processes.
#include <vector>

#include "model/robot_model.h"
#include "rollout/batch.h"
#include "rollout/metrics.h"
#include "rollout/stress.h"

namespace pronk::optimize {

class Evaluator {
 public:
  // threads <= 0: as many as the machine has. `runner`, if given, runs every batch
  // instead (it must outlive the Evaluator); `threads` is then unused.
  explicit Evaluator(int threads, rollout::BatchRunner* runner = nullptr);
  int threads() const { return threads_; }

  // One roll-out of `seconds` per setup. A setup the controller rejects (a cross-field
  // condition the box cannot express) counts as a fall at t = 0 with the reason.
  std::vector<rollout::RolloutMetrics> run(const model::RobotModel& model, const std::vector<rollout::Setup>& setups,
                                           double seconds) const;
  // Every setup under every scenario: result[i * scenarios.size() + k] is setup i under
  // scenario k. All roll-outs of a generation share the threads at once.
  std::vector<rollout::RolloutMetrics> run_scenarios(const model::RobotModel& model,
                                                     const std::vector<rollout::Setup>& setups,
                                                     const std::vector<rollout::Scenario>& scenarios,
                                                     double seconds) const;

 private:
  std::vector<rollout::RolloutMetrics> run_batch(const rollout::RolloutBatch& batch) const;

  int threads_;
  rollout::BatchRunner* runner_;
};

}  // namespace pronk::optimize
