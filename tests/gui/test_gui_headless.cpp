// The real GUI driven headlessly: GuiApp's frames rendered into an OSMesa buffer, the
// mouse and keys injected through ImGuiIO. A user's edits through the gait diagram, the
// shortcuts and the optimizer's buttons must change the parameters as the issue says,
// while the live simulation keeps running (its time advances, it is never reset).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "gait/legs.h"
#include "gait/patterns.h"
#include "gui/gait_drag.h"
#include "gui/keys.h"
#include "headless_gui.h"
#include "preset/preset.h"
#include "render/image.h"

namespace pronk::test {
namespace {

namespace fs = std::filesystem;
using gui::keys::kR;
using gui::keys::kS;
using gui::keys::kSpace;
using gui::keys::kZ;

// Small but at the layout's proportions (fonts scale with the height).
constexpr int kWidth = 1024, kHeight = 640;

// Distance of two cycle fractions on the circle, in [0, 0.5].
double circular(double a, double b) {
  const double d = gait::wrap01(a - b);
  return std::min(d, 1.0 - d);
}

// The screen point of a bar's middle (body) on its row.
ImVec2 bar_middle(const gui::GuiApp& app, int leg) {
  const auto& aps = app.setup().gait;
  const double duty = gait::is_fore(leg) ? aps.duty_fore : aps.duty_hind;
  const auto& ed = app.gait_editor();
  return ImVec2(ed.screen_x(aps, leg, gui::touchdown_position(aps, leg) + 0.5 * duty), ed.bar_y(leg));
}

// Every step of the live simulation's time during a drag moved forward.
void expect_running(const std::vector<double>& times) {
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GT(times[i], times[i - 1]) << "frame " << i << " of the drag";
}

class GuiHeadless : public ::testing::Test {
 protected:
  void SetUp() override {
    gui_ = std::make_unique<HeadlessGui>(kWidth, kHeight);
    // Past the settle time (0.5 s): the gait runs and the diagram has its layout.
    gui_->frames(24);
    ASSERT_TRUE(gui_->app().live().sim().walking());
  }
  gui::GuiApp& app() { return gui_->app(); }
  std::unique_ptr<HeadlessGui> gui_;
};

TEST_F(GuiHeadless, DraggingLhByAQuarterOfTheTrackChangesThePairLagByAQuarter) {
  const gait::ApsParams before = app().setup().gait;
  const double rh_touchdown = gui::touchdown_position(before, gait::RH);
  const int resets = app().live().resets();
  const float quarter = 0.25f * app().gait_editor().axis_width();
  const ImVec2 from = bar_middle(app(), gait::LH);
  const auto times = gui_->drag(from, ImVec2(from.x + quarter, from.y));

  const gait::ApsParams after = app().setup().gait;
  EXPECT_NEAR(gait::wrap01(after.lag_pair - before.lag_pair), 0.25, 0.01);
  // RH keeps its touch-down time: HL took the change the other way.
  EXPECT_NEAR(circular(gui::touchdown_position(after, gait::RH), rh_touchdown), 0.0, 1e-9);
  EXPECT_NEAR(circular(after.lag_hind, before.lag_hind - 0.25), 0.0, 0.01);
  EXPECT_EQ(after.lag_fore, before.lag_fore);
  EXPECT_EQ(after.duty_fore, before.duty_fore);
  EXPECT_EQ(after.duty_hind, before.duty_hind);
  // Walking trot (PL = HL = 0.5) dragged by a quarter: snapped to 75 % and 25 %.
  EXPECT_DOUBLE_EQ(after.lag_pair, 0.75);
  EXPECT_DOUBLE_EQ(after.lag_hind, 0.25);

  // Applied to the running robot, which never stopped or restarted.
  EXPECT_TRUE(app().live().setup().gait == after);
  expect_running(times);
  EXPECT_EQ(app().live().resets(), resets);
  EXPECT_EQ(app().history().undo_size(), 1u);  // the whole drag is one edit
}

TEST_F(GuiHeadless, DraggingAForeBarsEndChangesDutyAndCtrlZRestoresIt) {
  const rollout::Setup original = app().setup();
  const auto& aps = original.gait;
  const auto& ed = app().gait_editor();
  // Just inside LF's lift-off end.
  const ImVec2 end(ed.screen_x(aps, gait::LF, gui::touchdown_position(aps, gait::LF) + aps.duty_fore) - 2.0f,
                   ed.bar_y(gait::LF));
  const double t0 = app().live().time_s();
  const auto times = gui_->drag(end, ImVec2(end.x + 0.1f * ed.axis_width(), end.y));
  EXPECT_NEAR(app().setup().gait.duty_fore, aps.duty_fore + 0.1, 0.01);
  EXPECT_EQ(app().setup().gait.duty_hind, aps.duty_hind);
  EXPECT_EQ(app().setup().gait.lag_fore, aps.lag_fore);  // the touch-downs stay
  EXPECT_EQ(app().setup().gait.lag_pair, aps.lag_pair);
  expect_running(times);
  EXPECT_TRUE(app().dirty());
  EXPECT_NE(app().title().find('*'), std::string::npos);

  gui_->press(kZ, /*ctrl=*/true);
  EXPECT_TRUE(app().setup() == original);
  EXPECT_TRUE(app().live().setup() == original);
  EXPECT_FALSE(app().dirty());
  gui_->press(kZ, /*ctrl=*/true, /*shift=*/true);
  EXPECT_NEAR(app().setup().gait.duty_fore, aps.duty_fore + 0.1, 0.01);
  EXPECT_GT(app().live().time_s(), t0 + 0.3);
  EXPECT_EQ(app().live().resets(), 0);
}

TEST_F(GuiHeadless, TheGaitPhaseDoesNotJumpWhileABarIsDragged) {
  // The fore clock advances by the simulated time over D_f each frame, drag or not.
  const double cycle = app().setup().gait.cycle_fore_s;
  std::vector<double> phases, times;
  const ImVec2 from = bar_middle(app(), gait::RH);
  gui_->move_mouse(from);
  gui_->frame();
  gui_->mouse_button(0, true);
  for (int i = 0; i <= 10; ++i) {
    gui_->move_mouse(ImVec2(from.x + 6.0f * i, from.y));
    gui_->frame();
    phases.push_back(app().live().gait_state().fore_phase);
    times.push_back(app().live().gait_state().time_s);
  }
  gui_->mouse_button(0, false);
  gui_->frame();
  EXPECT_GT(circular(app().setup().gait.lag_hind, 0.5), 0.05);  // the drag did change HL
  for (std::size_t i = 1; i < phases.size(); ++i) {
    const double expected = (times[i] - times[i - 1]) / cycle;
    EXPECT_NEAR(gait::wrap01(phases[i] - phases[i - 1]), expected, 1e-6) << "frame " << i;
  }
}

TEST_F(GuiHeadless, CycleHandlesAndPatternButtons) {
  const auto& ed = app().gait_editor();
  // The fore handle dragged right by a quarter of the axis: D_f grows by a quarter, and
  // D_h with it (D_h = D_f is ticked).
  const ImVec2 handle(ed.cycle_handle_x(), ed.cycle_handle_y(/*fore=*/true));
  gui_->drag(handle, ImVec2(handle.x + 0.25f * ed.axis_width(), handle.y));
  EXPECT_NEAR(app().setup().gait.cycle_fore_s, 1.0, 0.011);
  EXPECT_EQ(app().setup().gait.cycle_hind_s, app().setup().gait.cycle_fore_s);
  EXPECT_TRUE(app().live().setup().gait == app().setup().gait);
  // One click on a built-in pattern.
  const auto pronk = ed.pattern_button("pronk");
  ASSERT_TRUE(pronk);
  gui_->click(*pronk);
  EXPECT_TRUE(app().setup().gait == gait::find_pattern("pronk")->aps);
  EXPECT_EQ(app().history().undo_size(), 2u);
  EXPECT_EQ(app().live().resets(), 0);
}

// A pattern picked while the robot walks blends in (issue 12): from the next LF
// touch-down the robot's pattern moves to the new one over the slider's strides, and
// the simulation goes on; with the slider at 0 the pattern acts at once.
TEST_F(GuiHeadless, APatternBlendsInWhileWalking) {
  const auto& ed = app().gait_editor();
  ASSERT_EQ(app().blend_strides(), 1.0);
  const gait::ApsParams bound = gait::find_pattern("bound")->aps;
  const gait::GaitClock& clock = app().live().sim().controller().motion_generator().clock();
  gui_->click(*ed.pattern_button("bound"));
  EXPECT_TRUE(app().setup().gait == bound);
  EXPECT_TRUE(clock.pending() || clock.in_transition());
  EXPECT_FALSE(clock.params() == bound);
  // Frame by frame: the blend advances, the robot's pattern arrives, nothing resets.
  bool saw_blend = false;
  for (int i = 0; i < 400 && !(clock.params() == bound); ++i) {
    gui_->frames(1);
    const bool mid = clock.in_transition() && clock.transition_progress() > 0.2 && clock.transition_progress() < 0.8;
    if (mid && !saw_blend) {   // for people: the diagram with the running pattern over the new one
      const fs::path dir = fs::path(PRONK_BINARY_DIR) / "test_output";
      fs::create_directories(dir);
      render::write_png(gui_->pixels(), dir / "gui_blending.png");
    }
    saw_blend |= mid;
  }
  EXPECT_TRUE(saw_blend);
  EXPECT_TRUE(clock.params() == bound);
  EXPECT_FALSE(clock.in_transition());
  EXPECT_EQ(app().live().resets(), 0);
  // At once with the slider at 0.
  app().blend_strides() = 0.0;
  gui_->click(*ed.pattern_button("trot"));
  gui_->frames(1);
  EXPECT_TRUE(clock.params() == gait::find_pattern("trot")->aps);
  EXPECT_FALSE(clock.pending());
}

// Opening a preset while walking blends into it without restarting the robot.
TEST_F(GuiHeadless, OpeningAPresetWhileWalkingBlendsIntoIt) {
  const double t0 = app().live().time_s();
  ASSERT_TRUE(app().open(fs::path(PRONK_SOURCE_DIR) / "presets" / "static_walk.json"));
  gui_->frames(1);
  EXPECT_GT(app().live().time_s(), t0);   // the same robot, still walking
  const auto target = preset::load(fs::path(PRONK_SOURCE_DIR) / "presets" / "static_walk.json").setup();
  EXPECT_TRUE(app().live().setup().gait == target.gait);
  const gait::GaitClock& clock = app().live().sim().controller().motion_generator().clock();
  EXPECT_TRUE(clock.pending() || clock.in_transition());
}

// The automatic gait in the GUI: opening presets/auto.json installs its family (it is not
// blended into like a preset of one gait), the simulation panel names the member running,
// and the command sliders' forward speed picks the gait live.
TEST_F(GuiHeadless, TheAutomaticGaitFollowsTheSpeedSlider) {
  ASSERT_TRUE(app().open(fs::path(PRONK_SOURCE_DIR) / "presets" / "auto.json"));
  gui_->frames(2);
  EXPECT_EQ(app().live().setup().family.members.size(), 3u);
  EXPECT_EQ(app().item_text("sim.auto_gait").value_or("(no automatic gait line)"),
            "automatic gait: static_walk (of 3 presets, by speed)");
  // The sliders' command at 0.3 m/s: the walking trot's side of the family.
  motion::Command c;
  c.forward_mps = 0.3;
  app().live().set_command_override(c);
  const auto trot = preset::load(fs::path(PRONK_SOURCE_DIR) / "presets" / "walking_trot.json");
  for (int i = 0; i < 400 && !(app().live().sim().setup().gait == trot.gait); ++i) gui_->frames(1);
  EXPECT_TRUE(app().live().sim().setup().gait == trot.gait);
  gui_->frames(1);
  EXPECT_EQ(app().item_text("sim.auto_gait").value_or(""), "automatic gait: walking_trot (of 3 presets, by speed)");
}

TEST_F(GuiHeadless, ShortcutsPlayPauseResetAndSave) {
  const fs::path dir = fs::path(PRONK_BINARY_DIR) / "test_output" / "gui_save";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Space pauses: the time stands still.
  gui_->press(kSpace);
  ASSERT_FALSE(app().live().playing());
  const double paused_at = app().live().time_s();
  gui_->frames(5);
  EXPECT_EQ(app().live().time_s(), paused_at);
  gui_->press(kSpace);
  EXPECT_TRUE(app().live().playing());
  // R resets to the standing start.
  gui_->press(kR);
  EXPECT_EQ(app().live().resets(), 1);
  EXPECT_LT(app().live().time_s(), 0.2);

  // An edit, then Save as into a fresh folder, then Ctrl+S after another edit.
  const ImVec2 from = bar_middle(app(), gait::RF);
  gui_->drag(from, ImVec2(from.x - 0.1f * app().gait_editor().axis_width(), from.y));
  ASSERT_TRUE(app().dirty());
  const fs::path file = dir / "edited.json";
  ASSERT_TRUE(app().save_as(file));
  EXPECT_FALSE(app().dirty());
  const ImVec2 again = bar_middle(app(), gait::RF);
  gui_->drag(again, ImVec2(again.x - 0.05f * app().gait_editor().axis_width(), again.y));
  ASSERT_TRUE(app().dirty());
  gui_->press(kS, /*ctrl=*/true);
  EXPECT_FALSE(app().dirty());
  const preset::Preset saved = preset::load(file);
  EXPECT_TRUE(saved.setup() == app().setup());
  EXPECT_NEAR(saved.gait.lag_fore, 0.35, 0.011);
  // Only the preset is left in the folder (the save was atomic: no temporary file).
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(GuiHeadless, ClosingWithoutChangesClosesAtOnce) {
  EXPECT_TRUE(app().request_close());
  EXPECT_TRUE(app().should_close());
}

TEST_F(GuiHeadless, ClosingWithUnsavedChangesAsksFirst) {
  const ImVec2 from = bar_middle(app(), gait::RF);
  gui_->drag(from, ImVec2(from.x + 0.1f * app().gait_editor().axis_width(), from.y));
  ASSERT_TRUE(app().dirty());
  EXPECT_FALSE(app().request_close());
  gui_->frames(2);
  EXPECT_FALSE(app().should_close());
  // Cancel keeps the window; the question comes again next time, and Discard closes.
  const auto cancel = app().item_centre("close.cancel");
  ASSERT_TRUE(cancel) << "no question was asked";
  gui_->click(*cancel);
  gui_->frame();  // the popup closes in the frame its button is released
  EXPECT_FALSE(app().should_close());
  EXPECT_FALSE(app().item_centre("close.cancel"));
  EXPECT_FALSE(app().request_close());
  gui_->frames(2);
  const auto discard = app().item_centre("close.discard");
  ASSERT_TRUE(discard);
  gui_->click(*discard);
  EXPECT_TRUE(app().should_close());
  EXPECT_TRUE(app().dirty());  // nothing was saved
}

TEST_F(GuiHeadless, DraggingTheRobotPushesIt) {
  const auto base = app().live().sim().state().base_pose.translation();
  const auto at = app().viewport_point(base);
  ASSERT_TRUE(at.has_value());
  gui_->move_mouse(*at);
  gui_->frame();
  gui_->mouse_button(0, true);
  gui_->frame();
  gui_->move_mouse(ImVec2(at->x + 120.0f, at->y));
  gui_->frames(3);
  const Eigen::Vector3d push = app().live().push();
  EXPECT_GT(push.norm(), 50.0);
  EXPECT_NEAR(push.z(), 0.0, 1e-12);
  gui_->mouse_button(0, false);
  gui_->frame();
  EXPECT_EQ(app().live().push().norm(), 0.0);
}

TEST_F(GuiHeadless, AFallIsShownAndResetBringsTheRobotBack) {
  app().live().push_for(Eigen::Vector3d(0, 1500.0, 0), 0.4);
  for (int i = 0; i < 60 && !app().live().fell(); ++i) gui_->frame();
  ASSERT_TRUE(app().live().fell());
  gui_->press(kR);
  EXPECT_FALSE(app().live().fell());
  gui_->frames(20);
  EXPECT_FALSE(app().live().fell());
  EXPECT_GT(app().live().sim().state().base_pose.translation().z(), 0.3);
}

TEST_F(GuiHeadless, TheOptimizerRunsFromItsButtonsWhileFramesGoOn) {
  auto& s = app().optimization_settings();
  s.free = {{"control.vmc.kp_pitch", 100.0, 400.0}, {"control.vmc.kd_pitch", 2.0, 20.0}};
  s.evaluations = 12;
  s.population = 6;
  s.rollout_seconds = 1.0;
  s.curriculum.clear();
  app().set_optimizer_threads(1);
  const rollout::Setup original = app().setup();

  auto tab = app().item_centre("tab.optimizer");
  ASSERT_TRUE(tab);
  gui_->click(*tab);
  auto start = app().item_centre("optimizer.start");
  ASSERT_TRUE(start) << "the optimizer tab did not open";
  const double sim_before = app().live().time_s();
  gui_->click(*start);
  ASSERT_TRUE(app().optimizer_error().empty()) << app().optimizer_error();

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  long frames_while_running = 0;
  double longest_frame_s = 0;
  while (app().optimizer_snapshot().state == gui::RunState::Running) {
    const auto f0 = Clock::now();
    gui_->frame();
    longest_frame_s = std::max(longest_frame_s, std::chrono::duration<double>(Clock::now() - f0).count());
    ++frames_while_running;
    ASSERT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 120.0) << "the optimizer did not finish";
  }
  const gui::OptimizerSnapshot snap = app().optimizer_snapshot();
  EXPECT_EQ(snap.state, gui::RunState::Finished) << snap.error;
  // Frames kept coming while 12 roll-outs ran in the background, and none waited for one.
  EXPECT_GE(frames_while_running, 10);
  EXPECT_LT(longest_frame_s, 1.0);
  EXPECT_GT(app().live().time_s(), sim_before);
  // The plot's data: every roll-out's cost and the running best.
  ASSERT_EQ(snap.costs.size(), 12u);
  ASSERT_EQ(snap.best_so_far.size(), 12u);
  for (std::size_t i = 1; i < snap.best_so_far.size(); ++i) EXPECT_LE(snap.best_so_far[i], snap.best_so_far[i - 1]);
  EXPECT_DOUBLE_EQ(snap.best_so_far.back(), *std::min_element(snap.costs.begin(), snap.costs.end()));
  ASSERT_TRUE(snap.best.has_value());

  // Preview runs the candidate live; Apply makes it current, and Ctrl+Z takes it back.
  gui_->click(*app().item_centre("optimizer.preview"));
  EXPECT_TRUE(app().previewing_best());
  EXPECT_TRUE(app().live().setup() == *snap.best);
  gui_->click(*app().item_centre("optimizer.apply"));
  EXPECT_TRUE(app().setup() == *snap.best);
  EXPECT_FALSE(app().previewing_best());
  const double kp = app().setup().control.vmc.pitch.kp;
  EXPECT_GE(kp, 100.0);
  EXPECT_LE(kp, 400.0);
  gui_->press(kZ, /*ctrl=*/true);
  EXPECT_TRUE(app().setup() == original);
}

}  // namespace
}  // namespace pronk::test
