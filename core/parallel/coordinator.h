#pragma once
// Rank 0 of a roll-out farm: a rollout::BatchRunner over the ranks of a job. Rank 0
// evaluates tasks too, on its own oneTBB threads, and hands the others out one at a time
// to the worker ranks (worker.h) as they ask, so a rank whose roll-outs fall early (and
// end early) simply asks more often. Every task's result goes back to its index, so the
// results are those of rollout::run_batch_locally, bit for bit, for any number of ranks.
//
// Faults: a worker that sends nothing (no result, no heartbeat) for FarmOptions::timeout_s
// is taken for dead; run() then waits for rank 0's own running roll-outs and throws
// FarmError naming the rank, and so does every later run(). The caller's last checkpoint
// is then the last finished generation.
#include <memory>
#include <string>
#include <vector>

#include "parallel/channel.h"
#include "parallel/farm_options.h"
#include "parallel/fingerprint.h"
#include "rollout/batch.h"

namespace pronk::parallel {

class Coordinator final : public rollout::BatchRunner {
 public:
  // The handshake: waits for every other rank's hello and compares its fingerprint with
  // `mine`. Throws FarmError naming the first rank that runs another build, robot model
  // or job, or that does not join within the timeout (after telling all ranks to stop).
  Coordinator(Channel& channel, const Fingerprint& mine, int threads, const FarmOptions& options = {});
  ~Coordinator() override;   // tells every worker to stop

  std::vector<rollout::ScenarioResult> run(const rollout::RolloutBatch& batch,
                                           const rollout::RunControl& control) override;
  std::string describe() const override;
  int ranks() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace pronk::parallel
