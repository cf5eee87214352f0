// CMA-ES in the GUI's background thread: it finishes a tiny budget with a snapshot per
// generation, pauses between generations, stops after the current one, bad settings
// fail at Start with nothing running, and the live robot stepping on the GUI's thread
// meanwhile changes none of its results (nothing mutable is shared).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "gui/live_sim.h"
#include "gui/optimizer_runner.h"
#include "preset/preset.h"

namespace pronk::gui {
namespace {

using namespace std::chrono_literals;

struct OptimizerRunnerTest : ::testing::Test {
  model::RobotModel model = model::RobotModel::load_default();
  rollout::Setup setup = preset::load(std::string(PRONK_SOURCE_DIR) + "/presets/walking_trot.json").setup();
  optimize::OptimizationSettings settings() const {
    optimize::OptimizationSettings s;
    s.free = {{"control.vmc.kp_pitch", 100.0, 400.0}, {"control.vmc.kd_pitch", 2.0, 20.0}};
    s.evaluations = 12;
    s.population = 6;
    s.rollout_seconds = 0.5;
    return s;
  }
  static OptimizerSnapshot wait_for(const OptimizerRunner& r, auto done, std::chrono::seconds limit = 120s) {
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
      OptimizerSnapshot s = r.snapshot();
      if (done(s) || std::chrono::steady_clock::now() - t0 > limit) return s;
      std::this_thread::sleep_for(10ms);
    }
  }
};

TEST_F(OptimizerRunnerTest, FinishesATinyBudgetAndOffersTheBest) {
  OptimizerRunner r(model);
  r.start(setup, settings(), 1);
  EXPECT_TRUE(r.active());
  const auto s = wait_for(r, [](const OptimizerSnapshot& s) { return s.state != RunState::Running; });
  EXPECT_EQ(s.state, RunState::Finished) << s.error;
  EXPECT_EQ(s.costs.size(), 12u);
  EXPECT_EQ(s.generations, 2);
  EXPECT_EQ(s.free_names, (std::vector<std::string>{"control.vmc.kp_pitch", "control.vmc.kd_pitch"}));
  ASSERT_TRUE(s.best.has_value());
  EXPECT_GE(s.best->control.vmc.pitch.kp, 100.0);
  EXPECT_LE(s.best->control.vmc.pitch.kp, 400.0);
  // Only the free parameters differ from the start.
  rollout::Setup back = *s.best;
  back.control.vmc.pitch = setup.control.vmc.pitch;
  EXPECT_TRUE(back == setup);
  EXPECT_FALSE(r.active());
}

TEST_F(OptimizerRunnerTest, PausesBetweenGenerationsAndResumes) {
  OptimizerRunner r(model);
  auto three = settings();
  three.evaluations = 18;
  r.start(setup, three, 1);
  wait_for(r, [](const OptimizerSnapshot& s) { return s.generations >= 1; });
  r.pause();
  // The generation under way (if any) completes; then nothing happens while paused.
  auto s = wait_for(r, [](const OptimizerSnapshot& s) { return !s.working; });
  ASSERT_EQ(s.state, RunState::Paused);
  const std::size_t done = s.costs.size();
  EXPECT_EQ(done % 6, 0u);
  EXPECT_LT(done, 18u);
  std::this_thread::sleep_for(400ms);
  EXPECT_EQ(r.snapshot().costs.size(), done);
  EXPECT_EQ(r.snapshot().state, RunState::Paused);
  r.resume();
  s = wait_for(r, [](const OptimizerSnapshot& s) { return s.state == RunState::Finished; });
  EXPECT_EQ(s.state, RunState::Finished);
  EXPECT_EQ(s.costs.size(), 18u);
}

TEST_F(OptimizerRunnerTest, StopEndsAfterTheCurrentGeneration) {
  OptimizerRunner r(model);
  auto many = settings();
  many.evaluations = 600;
  r.start(setup, many, 1);
  wait_for(r, [](const OptimizerSnapshot& s) { return s.generations >= 1; });
  r.stop();
  const auto s = wait_for(r, [](const OptimizerSnapshot& s) { return s.state != RunState::Running; });
  EXPECT_EQ(s.state, RunState::Stopped);
  EXPECT_EQ(s.costs.size() % 6, 0u);  // whole generations only
  EXPECT_LT(s.costs.size(), 600u);
  EXPECT_TRUE(s.best.has_value());
}

// As in the GUI: frames step the live simulation and read snapshots while the worker runs
// generations on two roll-out threads. The TSan build runs this for data races.
TEST_F(OptimizerRunnerTest, TheLiveSimulationAlongsideChangesNoResult) {
  OptimizerRunner alone(model);
  alone.start(setup, settings(), 2);
  const auto quiet = wait_for(alone, [](const OptimizerSnapshot& s) { return s.state != RunState::Running; });
  ASSERT_EQ(quiet.state, RunState::Finished) << quiet.error;

  OptimizerRunner r(model);
  LiveSim live(model, setup);
  r.start(setup, settings(), 2);
  int frames = 0;
  std::uint64_t seen = 0;
  OptimizerSnapshot s;
  for (const auto t0 = std::chrono::steady_clock::now(); (s = r.snapshot()).state == RunState::Running;) {
    EXPECT_GE(s.version, seen) << "the snapshot went back";
    seen = s.version;
    live.advance(0.01);
    ++frames;
    ASSERT_LT(std::chrono::steady_clock::now() - t0, 120s) << "the run did not finish";
  }
  ASSERT_EQ(s.state, RunState::Finished) << s.error;
  EXPECT_GT(frames, 0);
  EXPECT_GT(live.time_s(), 0.0);
  EXPECT_EQ(s.costs, quiet.costs);
  EXPECT_EQ(s.fell, quiet.fell);
  EXPECT_EQ(s.best_cost, quiet.best_cost);
  ASSERT_TRUE(s.best && quiet.best);
  EXPECT_TRUE(*s.best == *quiet.best);
}

TEST_F(OptimizerRunnerTest, BadSettingsFailAtStart) {
  OptimizerRunner r(model);
  auto bad = settings();
  bad.free.push_back({"control.vmc.no_such_gain", 0.0, 1.0});
  EXPECT_THROW(r.start(setup, bad, 1), std::invalid_argument);
  EXPECT_FALSE(r.active());
  EXPECT_EQ(r.snapshot().state, RunState::Idle);
}

}  // namespace
}  // namespace pronk::gui
