// The roll-out farm with ranks as threads (memory_channel.h): the results of one process
// for plain and scenario batches and for a whole optimization with a curriculum and the
// robust cost; a handshake that refuses another build or job; a worker that vanishes
// stopping the run with its name; and a cancelled batch that leaves the farm usable.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <thread>
#include <variant>

#include "memory_channel.h"
#include "optimize/gait_optimizer.h"
#include "parallel/coordinator.h"
#include "parallel/wire.h"
#include "parallel/worker.h"

using namespace pronk;

namespace {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

parallel::Fingerprint fingerprint() { return {1, 2, 3, "optimize test.json"}; }

// The worker ranks 1 .. ranks-1 as threads, each serving until rank 0 stops it.
class Workers {
 public:
  Workers(test::MemoryNetwork& net, std::vector<parallel::Fingerprint> prints, int threads,
          parallel::FarmOptions options = {}) {
    for (std::size_t k = 0; k < prints.size(); ++k) channels_.push_back(std::make_unique<test::MemoryChannel>(net, k + 1));
    ends_.resize(prints.size());
    for (std::size_t k = 0; k < prints.size(); ++k)
      threads_.emplace_back([this, k, f = prints[k], threads, options] {
        try {
          ends_[k] = parallel::serve(*channels_[k], f, threads, &starleth(), options);
        } catch (const parallel::FarmError& e) {
          ends_[k] = std::string(e.what());
        }
      });
  }
  // Waits for every worker to end: rank 0's coordinator must be gone (or never made).
  void join() {
    for (auto& t : threads_)
      if (t.joinable()) t.join();
  }
  ~Workers() { join(); }
  const std::variant<std::monostate, parallel::ServeEnd, std::string>& end(int rank) const { return ends_[rank - 1]; }
  bool abandoned(int rank) const { return channels_[rank - 1]->abandoned(); }

 private:
  std::vector<std::unique_ptr<test::MemoryChannel>> channels_;
  std::vector<std::variant<std::monostate, parallel::ServeEnd, std::string>> ends_;
  std::vector<std::thread> threads_;
};

std::vector<rollout::Setup> walking_trots(int n) {
  std::vector<rollout::Setup> out;
  for (int i = 0; i < n; ++i) {
    rollout::Setup s;
    s.command.forward_end_mps = 0.1 + 0.05 * i;
    s.control.vmc.pitch.kp = 200 + 150 * i;
    out.push_back(s);
  }
  return out;
}

std::string bytes_of(const std::vector<rollout::ScenarioResult>& results) {
  parallel::WireWriter w;
  for (const auto& r : results) parallel::write_result(w, r);
  return w.take();
}

}  // namespace

TEST(RolloutFarm, GivesTheResultsOfOneProcessForPlainAndScenarioBatches) {
  test::MemoryNetwork net(3);
  test::MemoryChannel zero(net, 0);
  Workers workers(net, {fingerprint(), fingerprint()}, 1);
  std::size_t last_done = 0;
  {
    parallel::Coordinator farm(zero, fingerprint(), 1);
    EXPECT_EQ(farm.describe(), "3 ranks x 1 thread");
    const auto setups = walking_trots(6);
    const rollout::RolloutBatch plain{&starleth(), &setups, nullptr, 0.6};
    rollout::RunControl control;
    control.progress = [&](std::size_t done, std::size_t total) {
      EXPECT_EQ(done, last_done + 1);
      EXPECT_EQ(total, 6u);
      last_done = done;
    };
    EXPECT_EQ(bytes_of(farm.run(plain, control)), bytes_of(rollout::run_batch_locally(plain, 1)));
    EXPECT_EQ(last_done, 6u);

    const model::RobotModel stage = starleth().with_limits(0.03, 25.0);
    const std::vector<rollout::Scenario> scenarios{
        {.name = "nominal"},
        {.name = "push", .pushes = {{0.3, 0.2, {0, 60, 0}}}},
        {.name = "slippery", .ground_friction = 0.4}};
    const rollout::RolloutBatch robust{&stage, &setups, &scenarios, 0.6};
    const auto farmed = farm.run(robust, {});
    const auto local = rollout::run_batch_locally(robust, 2);
    EXPECT_EQ(bytes_of(farmed), bytes_of(local));
    for (std::size_t i = 0; i < local.size(); ++i)
      EXPECT_EQ(optimize::rollout_cost(farmed[i].metrics, 0.6, {}, {}).total,
                optimize::rollout_cost(local[i].metrics, 0.6, {}, {}).total);
  }
  workers.join();
  // The workers did take part: more than their hello, requests and heartbeats.
  EXPECT_GT(net.sent(1) + net.sent(2), 2 * 2 + 10);
  EXPECT_EQ(std::get<parallel::ServeEnd>(workers.end(1)), parallel::ServeEnd::stopped);
  EXPECT_EQ(std::get<parallel::ServeEnd>(workers.end(2)), parallel::ServeEnd::stopped);
  // Every rank said bye: all end MPI normally.
  EXPECT_FALSE(zero.abandoned());
  EXPECT_FALSE(workers.abandoned(1));
  EXPECT_FALSE(workers.abandoned(2));
}

TEST(RolloutFarm, AnOptimizationIsTheSameOnAFarm) {
  optimize::OptimizationSettings o;
  o.free = {{"control.vmc.kp_pitch", 0, 1000}, {"control.vmc.kd_pitch", 0, 40}};
  o.evaluations = 18;
  o.rollout_seconds = 0.8;
  o.seed = 3;
  o.scenarios.rollouts = 2;   // the robust cost: scenario batches
  o.curriculum = {{0.0, 0.0, 30.0, 0.0}, {0.5, 0.03, 25.0, 1.0}};   // stage models with other limits
  o.advance_success_fraction = 0.0;
  rollout::Setup start;
  start.command.forward_end_mps = 0.2;

  optimize::GaitOptimizer alone(starleth(), start, o, 2);
  alone.start_cost();
  while (!alone.finished()) alone.step();

  test::MemoryNetwork net(3);
  test::MemoryChannel zero(net, 0);
  Workers workers(net, {fingerprint(), fingerprint()}, 2);
  parallel::Coordinator farm(zero, fingerprint(), 1);
  optimize::GaitOptimizer farmed(starleth(), start, o, 1, &farm);
  EXPECT_EQ(farmed.start_cost().total, alone.start_cost().total);
  while (!farmed.finished()) farmed.step();

  EXPECT_EQ(farmed.stage(), 1);
  ASSERT_EQ(farmed.history().size(), alone.history().size());
  for (std::size_t i = 0; i < alone.history().size(); ++i) {
    EXPECT_EQ(farmed.history()[i].cost.total, alone.history()[i].cost.total) << i;
    EXPECT_EQ(farmed.history()[i].cost.terms, alone.history()[i].cost.terms) << i;
    EXPECT_EQ(farmed.history()[i].x, alone.history()[i].x) << i;
  }
  nlohmann::json a = alone.save(), b = farmed.save();
  a.erase("busy_s");   // wall time
  b.erase("busy_s");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(RolloutFarm, RefusesARankWithAnotherBuildOrJob) {
  for (int which = 0; which < 2; ++which) {
    parallel::Fingerprint other = fingerprint();
    (which == 0 ? other.build : other.job) += 1;
    other.job_name = "optimize other.json";
    test::MemoryNetwork net(3);
    test::MemoryChannel zero(net, 0);
    Workers workers(net, {fingerprint(), other}, 1);
    try {
      parallel::Coordinator farm(zero, fingerprint(), 1);
      ADD_FAILURE() << "rank 2 was accepted";
    } catch (const parallel::FarmError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("rank 2"), std::string::npos) << what;
      EXPECT_NE(what.find(which == 0 ? "another pronk build" : "other.json"), std::string::npos) << what;
    }
    workers.join();
    EXPECT_EQ(std::get<parallel::ServeEnd>(workers.end(1)), parallel::ServeEnd::refused);
    EXPECT_EQ(std::get<parallel::ServeEnd>(workers.end(2)), parallel::ServeEnd::refused);
  }
}

TEST(RolloutFarm, AVanishedWorkerStopsTheRunWithItsName) {
  parallel::FarmOptions fast;
  fast.heartbeat_s = 0.05;
  fast.timeout_s = 1.0;
  test::MemoryNetwork net(3);
  test::MemoryChannel zero(net, 0);
  // Rank 2 vanishes right after asking for work: rank 0 hands it a roll-out that never
  // comes back, so the batch cannot end without noticing (by a count of messages it
  // could return its first roll-out and vanish holding none, and the others finished
  // the batch before the timeout: a test that failed one run in ten).
  net.cut_after_first(2, parallel::protocol::Kind::request);
  Workers workers(net, {fingerprint(), fingerprint()}, 1, fast);
  {
    parallel::Coordinator farm(zero, fingerprint(), 1, fast);
    const auto setups = walking_trots(8);
    const rollout::RolloutBatch batch{&starleth(), &setups, nullptr, 0.6};
    const auto start = std::chrono::steady_clock::now();
    try {
      farm.run(batch, {});
      ADD_FAILURE() << "the batch finished without rank 2";
    } catch (const parallel::FarmError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("rank 2 (pid "), std::string::npos) << what;
      EXPECT_NE(what.find("sent nothing for"), std::string::npos) << what;
    }
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GE(waited, 1.0);
    EXPECT_LT(waited, 10.0);
    // The farm stays stopped.
    EXPECT_THROW(farm.run(batch, {}), parallel::FarmError);
  }
  workers.join();
  EXPECT_EQ(std::get<parallel::ServeEnd>(workers.end(1)), parallel::ServeEnd::stopped);
  // The vanished rank, on its side, finds rank 0 silent.
  const std::string* lost = std::get_if<std::string>(&workers.end(2));
  ASSERT_NE(lost, nullptr);
  EXPECT_NE(lost->find("rank 0 sent nothing"), std::string::npos) << *lost;
  // With a rank gone, every rank ends without waiting for it (no MPI_Finalize).
  EXPECT_TRUE(zero.abandoned());
  EXPECT_TRUE(workers.abandoned(1));
  EXPECT_TRUE(workers.abandoned(2));
}

TEST(RolloutFarm, ACancelledBatchLeavesTheFarmUsable) {
  test::MemoryNetwork net(2);
  test::MemoryChannel zero(net, 0);
  Workers workers(net, {fingerprint()}, 1);
  {
    parallel::Coordinator farm(zero, fingerprint(), 1);
    const auto setups = walking_trots(8);
    const rollout::RolloutBatch batch{&starleth(), &setups, nullptr, 0.6};
    std::stop_source stop;
    rollout::RunControl control;
    control.stop = stop.get_token();
    control.progress = [&](std::size_t done, std::size_t) {
      if (done == 2) stop.request_stop();
    };
    EXPECT_THROW(farm.run(batch, control), rollout::Cancelled);
    EXPECT_EQ(bytes_of(farm.run(batch, {})), bytes_of(rollout::run_batch_locally(batch, 1)));
  }
}
