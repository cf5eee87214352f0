// The robustness suite in the GUI's background thread, without the UI (test_gui_stress
// drives it through the Stress tab): the report is the one rollout::run_stress gives,
// progress only counts up while the live robot steps on the GUI's thread, a cancel ends
// the run as Stopped with no report, and a new start replaces a run under way. The TSan
// build runs these for data races between the worker, its roll-out threads and the GUI.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "gui/live_sim.h"
#include "gui/stress_runner.h"
#include "preset/preset.h"

namespace pronk::gui {
namespace {

using namespace std::chrono_literals;

struct StressRunnerTest : ::testing::Test {
  model::RobotModel model = model::RobotModel::load_default();
  rollout::Setup setup = preset::load(std::string(PRONK_SOURCE_DIR) + "/presets/walking_trot.json").setup();
  // Scenarios of several kinds (payload, terrain, noise) on two threads, kept short.
  static rollout::StressOptions short_suite() {
    rollout::StressOptions o{1.0, 1, 2};
    o.only = {"nominal", "payload_3kg", "step_up_5cm", "noise_seed_1"};
    return o;
  }
  // Polls like the GUI's frames do, stepping `live` in between (if given).
  static StressSnapshot wait_while_running(const StressRunner& r, LiveSim* live = nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    StressSnapshot s;
    std::size_t done = 0;
    while ((s = r.snapshot()).state == RunState::Running) {
      EXPECT_GE(s.done, done) << "progress went back";
      done = s.done;
      // A frame: the live robot steps, or the GUI idles (not a busy loop on the mutex).
      if (live)
        live->advance(0.01);
      else
        std::this_thread::sleep_for(10ms);
      if (std::chrono::steady_clock::now() - t0 > 120s) {
        ADD_FAILURE() << "the stress run did not end";
        break;
      }
    }
    return s;
  }
};

TEST_F(StressRunnerTest, ReportsWhatRunStressGivesWhileTheLiveRobotSteps) {
  const auto options = short_suite();
  StressRunner r(model);
  LiveSim live(model, setup);
  r.start(setup, options);
  EXPECT_TRUE(r.active());
  const StressSnapshot s = wait_while_running(r, &live);
  ASSERT_EQ(s.state, RunState::Finished) << s.error;
  EXPECT_FALSE(r.active());
  EXPECT_GT(live.time_s(), 0.0);

  const rollout::StressReport direct = rollout::run_stress(model, setup, options);
  ASSERT_TRUE(s.report);
  ASSERT_EQ(s.report->entries.size(), 4u);
  ASSERT_EQ(direct.entries.size(), 4u);
  EXPECT_EQ(s.total, 4u);
  EXPECT_EQ(s.done, 4u);
  for (std::size_t i = 0; i < direct.entries.size(); ++i) {
    const auto &want = direct.entries[i], &got = s.report->entries[i];
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.survived, want.survived) << want.name;
    EXPECT_EQ(got.fall_time_s, want.fall_time_s) << want.name;
    EXPECT_EQ(got.mean_speed_mps, want.mean_speed_mps) << want.name;
    EXPECT_EQ(got.min_body_height_m, want.min_body_height_m) << want.name;
  }
  EXPECT_EQ(s.report->score, direct.score);
}

TEST_F(StressRunnerTest, CancelEndsTheRunAsStoppedWithNoReport) {
  // One thread: a cancel right after the start lets at most the first roll-out finish.
  rollout::StressOptions options{2.0, 3, 1};
  StressRunner r(model);
  r.start(setup, options);
  r.cancel();
  const StressSnapshot asked = r.snapshot();
  EXPECT_TRUE(asked.cancelling || asked.state != RunState::Running);
  const StressSnapshot s = wait_while_running(r);
  EXPECT_EQ(s.state, RunState::Stopped);
  EXPECT_FALSE(s.cancelling);
  EXPECT_LE(s.done, 1u);
  EXPECT_LT(s.done, s.total);
  EXPECT_FALSE(s.report);
}

TEST_F(StressRunnerTest, ANewStartReplacesTheRunUnderWay) {
  StressRunner r(model);
  r.start(setup, {2.0, 3, 1});
  rollout::Setup other = setup;
  other.gait.lag_pair = 0.6;
  auto options = short_suite();
  options.only = {"nominal"};
  r.start(other, options);
  const StressSnapshot s = wait_while_running(r);
  ASSERT_EQ(s.state, RunState::Finished) << s.error;
  EXPECT_TRUE(s.setup == other);
  EXPECT_EQ(s.total, 1u);
  ASSERT_TRUE(s.report);
  ASSERT_EQ(s.report->entries.size(), 1u);
  EXPECT_EQ(s.report->entries[0].name, "nominal");
}

}  // namespace
}  // namespace pronk::gui
