#include "optimize/evaluator.h"

#include <algorithm>
#include <thread>

namespace pronk::optimize {

Evaluator::Evaluator(int threads, rollout::BatchRunner* runner)
    : threads_(threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))),
      runner_(runner) {}

std::vector<rollout::RolloutMetrics> Evaluator::run_batch(const rollout::RolloutBatch& batch) const {
  const auto results = runner_ ? runner_->run(batch, {}) : rollout::run_batch_locally(batch, threads_);
  std::vector<rollout::RolloutMetrics> out;
  out.reserve(results.size());
  for (const auto& r : results) out.push_back(r.metrics);
  return out;
}

std::vector<rollout::RolloutMetrics> Evaluator::run(const model::RobotModel& model,
                                                     const std::vector<rollout::Setup>& setups,
                                                     double seconds) const {
  return run_batch({&model, &setups, nullptr, seconds});
}

std::vector<rollout::RolloutMetrics> Evaluator::run_scenarios(const model::RobotModel& model,
                                                               const std::vector<rollout::Setup>& setups,
                                                               const std::vector<rollout::Scenario>& scenarios,
                                                               double seconds) const {
  return run_batch({&model, &setups, &scenarios, seconds});
}

}  // namespace pronk::optimize
