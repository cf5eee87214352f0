// Input faster than frames through the real GUI: raw events queued as the window's GLFW
// callbacks queue them, several before one frame, as a quick tap, a click right after a
// move, or a remote desktop delivers them. Dear ImGui 1.86 reads one state per frame;
// without the input queue each of these taps and clicks was lost (issue 16).
#include <gtest/gtest.h>

#include <imgui.h>

#include <filesystem>
#include <string>
#include <vector>

#include "gait/patterns.h"
#include "gui/keys.h"
#include "headless_gui.h"
#include "preset/preset.h"

namespace pronk::test {
namespace {

namespace fs = std::filesystem;
namespace keys = gui::keys;

constexpr int kWidth = 1024, kHeight = 640;

class GuiFastInput : public ::testing::Test {
 protected:
  void SetUp() override {
    gui_ = std::make_unique<HeadlessGui>(kWidth, kHeight);
    gui_->frames(24);  // past the settle time: the gait runs, every panel has its layout
  }
  gui::GuiApp& app() { return gui_->app(); }
  ImVec2 at(const std::string& id) {
    const auto p = app().item_centre(id);
    EXPECT_TRUE(p) << id << " was not drawn";
    return p.value_or(ImVec2(-1, -1));
  }
  ImVec2 pattern(const char* name) {
    const auto p = app().gait_editor().pattern_button(name);
    EXPECT_TRUE(p) << "no pattern button " << name;
    return p.value_or(ImVec2(-1, -1));
  }
  // Frames until the queue has handed out every event, and one more for what they
  // started (a popup closing, a tab's contents) to be drawn.
  void settle() {
    const int n = gui_->frames_until_input_taken();
    EXPECT_EQ(gui_->pending_input(), 0u) << "still queued after " << n << " frames";
    gui_->frame();
  }
  // One left click at `p` right after the move there, all before one frame.
  void quick_click(ImVec2 p) {
    gui_->move_mouse(p);
    gui_->mouse_button(0, true);
    gui_->mouse_button(0, false);
  }
  std::unique_ptr<HeadlessGui> gui_;
};

TEST_F(GuiFastInput, ATapOfCtrlSSaves) {
  const fs::path dir = fs::path(PRONK_BINARY_DIR) / "test_output" / "gui_fast_save";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "tapped.json";
  gui_->click(pattern("bound"));
  ASSERT_TRUE(app().save_as(file));
  gui_->click(pattern("pronk"));
  ASSERT_TRUE(app().dirty());

  gui_->tap(keys::kS, /*ctrl=*/true);  // Ctrl down, S down, S up, Ctrl up
  gui_->frame();
  EXPECT_FALSE(app().dirty()) << "saved in the first frame";
  settle();
  EXPECT_TRUE(preset::load(file).gait == gait::find_pattern("pronk")->aps);
}

TEST_F(GuiFastInput, SpaceAndRActOncePerTap) {
  gui_->tap(keys::kSpace);
  settle();
  EXPECT_FALSE(app().live().playing());
  // Two taps before one frame: paused, played, paused again.
  gui_->tap(keys::kSpace);
  gui_->tap(keys::kSpace);
  settle();
  EXPECT_FALSE(app().live().playing());
  gui_->tap(keys::kR);
  gui_->tap(keys::kR);
  settle();
  EXPECT_EQ(app().live().resets(), 2);
}

TEST_F(GuiFastInput, AClickRightAfterAMoveOntoATabOpensIt) {
  // Hovering the Plots tab first: ImGui 1.86's tabs take no click in the frame the
  // pointer arrives from another item.
  gui_->move_mouse(at("tab.plots"));
  gui_->frame();
  ASSERT_FALSE(app().item_centre("optimizer.start")) << "the optimizer tab is open already";
  quick_click(at("tab.optimizer"));
  settle();
  EXPECT_TRUE(app().item_centre("optimizer.start")) << "the optimizer tab did not open";
}

TEST_F(GuiFastInput, AQuickClickOnAPatternButtonAppliesIt) {
  gui_->move_mouse(pattern("pronk"));
  gui_->frame();
  quick_click(pattern("bound"));
  settle();
  EXPECT_TRUE(app().setup().gait == gait::find_pattern("bound")->aps);
  EXPECT_TRUE(app().live().setup().gait == app().setup().gait);
  EXPECT_EQ(app().history().undo_size(), 1u);
}

TEST_F(GuiFastInput, FiveFastCtrlZUndoFiveEdits) {
  const std::vector<const char*> patterns = {"bound", "pronk", "pace", "half_bound", "transverse_gallop",
                                             "rotary_gallop"};
  for (const char* p : patterns) gui_->click(pattern(p));
  ASSERT_EQ(app().history().undo_size(), 6u);
  ASSERT_TRUE(app().setup().gait == gait::find_pattern("rotary_gallop")->aps);

  gui_->key(keys::kLeftControl, true);
  for (int i = 0; i < 5; ++i) {
    gui_->key(keys::kZ, true);
    gui_->key(keys::kZ, false);
  }
  gui_->key(keys::kLeftControl, false);
  settle();
  // Exactly five: back to the first edit, not to the preset, not one short.
  EXPECT_TRUE(app().setup().gait == gait::find_pattern("bound")->aps);
  EXPECT_EQ(app().history().undo_size(), 1u);
  EXPECT_EQ(app().history().redo_size(), 5u);
}

TEST_F(GuiFastInput, TextTypedFastIntoANumericFieldKeepsEveryCharacter) {
  // Ctrl+click turns a slider into a text field (ImGui 1.86); then "0.35" and Enter,
  // with every key's press, character and release queued before one frame.
  const ImVec2 slider = at("param.gait.lag_fore");
  ASSERT_NE(app().setup().gait.lag_fore, 0.35);
  gui_->move_mouse(slider);
  gui_->key(keys::kLeftControl, true);
  gui_->mouse_button(0, true);
  gui_->mouse_button(0, false);
  gui_->key(keys::kLeftControl, false);
  gui_->type("0.35");
  gui_->key(keys::kEnter, true);
  gui_->key(keys::kEnter, false);
  settle();
  EXPECT_DOUBLE_EQ(app().setup().gait.lag_fore, 0.35);
  EXPECT_FALSE(ImGui::GetIO().WantTextInput) << "Enter ended the typing";
  EXPECT_DOUBLE_EQ(app().live().setup().gait.lag_fore, 0.35);
  EXPECT_EQ(app().history().undo_size(), 1u);  // the typing is one edit
}

// The simulation panel's engine switch restarts the live robot in MuJoCo, which keeps
// walking there, and Ctrl+Z brings Bullet back.
TEST_F(GuiFastInput, TheEngineSwitchRestartsTheRobotInMujoco) {
  if (!sim::mujoco_available()) GTEST_SKIP() << "this build has no MuJoCo";
  const int resets = app().live().resets();
  quick_click(at("sim.engine.mujoco"));
  settle();
  EXPECT_EQ(app().setup().simulation.engine, sim::EngineKind::MuJoCo);
  EXPECT_EQ(app().live().setup().simulation.engine, sim::EngineKind::MuJoCo);
  EXPECT_EQ(app().live().resets(), resets + 1);
  gui_->frames(120);   // 2 s of the walking trot in MuJoCo
  EXPECT_GT(app().live().sim().state().base_pose.translation().z(), 0.3);
  EXPECT_FALSE(app().live().fell());
  gui_->tap(keys::kZ, /*ctrl=*/true);
  settle();
  EXPECT_EQ(app().setup().simulation.engine, sim::EngineKind::Bullet);
  EXPECT_EQ(app().live().setup().simulation.engine, sim::EngineKind::Bullet);
  EXPECT_EQ(app().live().resets(), resets + 2);
}

}  // namespace
}  // namespace pronk::test
