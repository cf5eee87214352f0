#include "rollout/batch.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <mutex>
#include <thread>

#include "rollout/tbb_handoff.h"

namespace pronk::rollout {

std::size_t RolloutBatch::size() const {
  if (!setups) return 0;
  return scenarios ? setups->size() * scenarios->size() : setups->size();
}

ScenarioResult run_task(const RolloutBatch& b, std::size_t i) {
  ScenarioResult r;
  try {
    if (b.scenarios) {
      const std::size_t k = b.scenarios->size();
      r = run_scenario(*b.model, (*b.setups)[i / k], (*b.scenarios)[i % k], b.seconds);
    } else {
      r.metrics = run_rollout(*b.model, (*b.setups)[i], {b.seconds, true}).metrics;
    }
  } catch (const std::invalid_argument& e) {
    r.metrics = rejected_setup_metrics(e.what());
  }
  return r;
}

std::vector<ScenarioResult> run_batch_locally(const RolloutBatch& b, int threads, const RunControl& control) {
  const std::size_t n = b.size();
  std::vector<ScenarioResult> results(n);
  std::mutex mutex;  // one progress call at a time, so `done` arrives in order
  std::size_t done = 0;
  bool skipped = false;
  const int workers = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  tbb::task_arena arena(workers);
  TbbJoin join;  // TSan cannot see oneTBB's hand-overs: rollout/tbb_handoff.h
  arena.execute([&] {
    // One roll-out per task: they take 0.1-1 s each, far more than scheduling costs.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), TbbTask([&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i < r.end(); ++i) {
        if (control.stop.stop_requested()) {
          std::lock_guard lock(mutex);
          skipped = true;
          continue;
        }
        results[i] = run_task(b, i);
        std::lock_guard lock(mutex);
        ++done;
        if (control.progress) control.progress(done, n);
      }
    }, &join));
  });
  join.joined();
  // A skipped roll-out has no result: a partial vector would read as survivals.
  if (skipped) throw Cancelled();
  return results;
}

}  // namespace pronk::rollout
