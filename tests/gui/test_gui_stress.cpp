// The Stress tab through the real UI: its button runs the robustness suite in the
// background while frames and the live robot go on, and the table then shows every
// scenario with the score that rollout::run_stress gives on the same parameters; Cancel
// ends a run early, with no table of made-up results.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "gui/keys.h"
#include "headless_gui.h"
#include "model/robot_model.h"
#include "rollout/stress.h"

namespace pronk::test {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kWidth = 1024, kHeight = 640;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

class GuiStress : public ::testing::Test {
 protected:
  // The GUI on presets/<preset>.json with the Stress tab open.
  void open(const std::string& preset) {
    gui_ = std::make_unique<HeadlessGui>(kWidth, kHeight, preset);
    gui_->frames(2);
    auto tab = app().item_centre("tab.stress");
    ASSERT_TRUE(tab);
    gui_->click(*tab);
    ASSERT_TRUE(app().item_centre("stress.start")) << "the stress tab did not open";
  }
  gui::GuiApp& app() { return gui_->app(); }
  std::unique_ptr<HeadlessGui> gui_;
};

TEST_F(GuiStress, TheButtonRunsTheSuiteInTheBackgroundAndTheTableShowsItsReport) {
  // The bound falls in some scenarios (2 of 16 when written), so FELL rows are checked too.
  open("bound");
  if (HasFatalFailure()) return;
  // Pushes come after 3 s of gait: 5 s lets them act. One noise seed keeps it short.
  const rollout::StressOptions options{5.0, 1, 2};
  app().stress_options() = options;
  const double sim_before = app().live().time_s();
  gui_->click(*app().item_centre("stress.start"));
  ASSERT_EQ(app().stress_snapshot().state, gui::RunState::Running);

  const auto t0 = Clock::now();
  long frames_while_running = 0;
  std::size_t last_done = 0;
  while (app().stress_snapshot().state == gui::RunState::Running) {
    gui_->frame();
    ++frames_while_running;
    EXPECT_GE(app().stress_snapshot().done, last_done) << "progress went back";
    last_done = app().stress_snapshot().done;
    ASSERT_LT(since(t0), 120.0) << "the stress run did not finish";
  }
  gui_->frame();  // the frame that draws the finished table
  const gui::StressSnapshot& snap = app().stress_snapshot();
  ASSERT_EQ(snap.state, gui::RunState::Finished) << snap.error;
  EXPECT_GE(frames_while_running, 5);
  EXPECT_GT(app().live().time_s(), sim_before) << "the live robot stopped while the suite ran";

  const model::RobotModel robot = model::RobotModel::load_default();
  const rollout::StressReport direct = rollout::run_stress(robot, app().setup(), options);
  ASSERT_TRUE(snap.report);
  ASSERT_EQ(snap.report->entries.size(), direct.entries.size());
  EXPECT_EQ(snap.total, direct.entries.size());
  EXPECT_EQ(snap.done, direct.entries.size());
  EXPECT_EQ(app().item_text("stress.progress"),
            "finished: " + std::to_string(direct.entries.size()) + " / " + std::to_string(direct.entries.size()) +
                " roll-outs");

  for (std::size_t i = 0; i < direct.entries.size(); ++i) {
    const rollout::StressEntry &want = direct.entries[i], &got = snap.report->entries[i];
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.survived, want.survived) << want.name;
    EXPECT_EQ(got.missed_obstacle, want.missed_obstacle) << want.name;
    EXPECT_EQ(got.fall_time_s, want.fall_time_s) << want.name;
    EXPECT_EQ(got.mean_speed_mps, want.mean_speed_mps) << want.name;
    EXPECT_EQ(got.min_body_height_m, want.min_body_height_m) << want.name;
    // What the row shows: the name, the verdict, when it fell, the speed ... and why.
    const auto row = app().item_text("stress.row." + want.name);
    ASSERT_TRUE(row) << want.name << " is not in the table";
    // A scenario not survived either fell (with its time) or missed its obstacle (no time).
    char fell[32] = "-", speed[32];
    if (want.fall_time_s >= 0) std::snprintf(fell, sizeof fell, "%.2f s", want.fall_time_s);
    EXPECT_EQ(want.fall_time_s >= 0, !want.survived && !want.missed_obstacle) << want.name;
    std::snprintf(speed, sizeof speed, "%.3f m/s", want.mean_speed_mps);
    const std::string verdict = want.survived ? "survived" : (want.missed_obstacle ? "MISSED" : "FELL");
    const std::string start = want.name + " | " + verdict + " | " + fell + " | " + speed;
    EXPECT_EQ(row->substr(0, start.size()), start);
    if (!want.fall_reason.empty()) {
      EXPECT_TRUE(row->ends_with(" | " + want.fall_reason)) << *row;
    }
  }
  char score[64];
  std::snprintf(score, sizeof score, "%d / %zu = %.3f", direct.survived(), direct.entries.size(), direct.score);
  EXPECT_EQ(app().item_text("stress.score"), std::string(score));
}

TEST_F(GuiStress, CancelEndsARunBetweenRollOuts) {
  open("walking_trot");
  if (HasFatalFailure()) return;
  // 20 roll-outs of 30 s on one thread: far longer than the test waits.
  app().stress_options() = {30.0, 5, 1};
  gui_->click(*app().item_centre("stress.start"));
  ASSERT_EQ(app().stress_snapshot().state, gui::RunState::Running);
  const auto t0 = Clock::now();
  while (app().stress_snapshot().done == 0) {
    gui_->frame();
    ASSERT_LT(since(t0), 60.0) << "no roll-out finished";
  }
  const auto cancelled_at = Clock::now();
  gui_->click(*app().item_centre("stress.cancel"));
  while (app().stress_snapshot().state == gui::RunState::Running) {
    gui_->frame();
    ASSERT_LT(since(cancelled_at), 20.0) << "Cancel did not stop the run";
  }
  gui_->frame();
  const gui::StressSnapshot& snap = app().stress_snapshot();
  EXPECT_EQ(snap.state, gui::RunState::Stopped);
  EXPECT_LT(snap.done, snap.total);
  EXPECT_FALSE(snap.report);
  EXPECT_FALSE(app().item_text("stress.score")) << "a cancelled run shows no score";
  const auto progress = app().item_text("stress.progress");
  ASSERT_TRUE(progress);
  EXPECT_EQ(progress->rfind("cancelled: ", 0), 0u) << *progress;
}

// The severity field, typed into through the real UI (Ctrl+click, "2", Enter), makes the
// next run the harder suite: its 10 cm steps and its friction of 0.2 are in the report.
TEST_F(GuiStress, TheSeverityFieldMakesTheNextRunHarder) {
  open("stand");
  if (HasFatalFailure()) return;
  app().stress_options().seconds = 1.0;
  app().stress_options().noise_seeds = 0;
  const auto field = app().item_centre("stress.severity");
  ASSERT_TRUE(field);
  gui_->move_mouse(*field);
  gui_->key(gui::keys::kLeftControl, true);
  gui_->mouse_button(0, true);
  gui_->mouse_button(0, false);
  gui_->key(gui::keys::kLeftControl, false);
  gui_->type("2");
  gui_->key(gui::keys::kEnter, true);
  gui_->key(gui::keys::kEnter, false);
  gui_->frames_until_input_taken();
  gui_->frame();
  EXPECT_DOUBLE_EQ(app().stress_options().severity, 2.0);
  gui_->click(*app().item_centre("stress.start"));
  const auto t0 = Clock::now();
  while (app().stress_snapshot().state == gui::RunState::Running) {
    gui_->frame();
    ASSERT_LT(since(t0), 60.0) << "the stress run did not finish";
  }
  gui_->frame();
  const gui::StressSnapshot& snap = app().stress_snapshot();
  ASSERT_TRUE(snap.report) << snap.error;
  EXPECT_DOUBLE_EQ(snap.report->severity, 2.0);
  std::vector<std::string> names;
  for (const auto& e : snap.report->entries) names.push_back(e.name);
  EXPECT_NE(std::find(names.begin(), names.end(), "step_up_10cm"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "low_friction_0.2"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "step_up_5cm"), names.end());
}

}  // namespace
}  // namespace pronk::test
