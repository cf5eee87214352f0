// Saving from the GUI when the disk says no: into a folder that turned read-only, onto a
// full disk, and "Save and close" that cannot save. The real UI is driven headlessly.
// The edits must survive every failure (still there, still marked unsaved), the file on
// disk must stay as it was, the "Not saved" dialog must say why, and saving elsewhere
// through that dialog's Save as... must work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "gait/legs.h"
#include "gui/gait_drag.h"
#include "gui/keys.h"
#include "headless_gui.h"
#include "preset/preset.h"
#include "scratch_mount.h"

namespace pronk::test {
namespace {

namespace fs = std::filesystem;
using gui::keys::kBackspace;
using gui::keys::kS;

constexpr int kWidth = 1024, kHeight = 640;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class GuiSaveFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!disk_.available()) GTEST_SKIP() << disk_.why();
    file_ = disk_.path() / "gait.json";
    fs::copy_file(fs::path(PRONK_SOURCE_DIR) / "presets" / "walking_trot.json", file_);
    gui_ = std::make_unique<HeadlessGui>(kWidth, kHeight, file_.string());
    gui_->frames(24);
    // An edit through the gait diagram: RF's bar moved a tenth of the cycle earlier.
    const auto& aps = app().setup().gait;
    const auto& ed = app().gait_editor();
    const ImVec2 from(ed.screen_x(aps, gait::RF, gui::touchdown_position(aps, gait::RF) + 0.5 * aps.duty_fore),
                      ed.bar_y(gait::RF));
    gui_->drag(from, ImVec2(from.x - 0.1f * ed.axis_width(), from.y));
    ASSERT_TRUE(app().dirty());
    edited_ = app().setup();
    on_disk_ = read(file_);
  }
  void TearDown() override {
    gui_.reset();
    disk_.set_read_only(false);
  }
  gui::GuiApp& app() { return gui_->app(); }
  void click(const std::string& id) {
    const auto at = app().item_centre(id);
    ASSERT_TRUE(at.has_value()) << id << " is not on the screen";
    gui_->click(*at);
  }
  // The edits are where they were, unsaved, and the file is untouched.
  void expect_edits_kept() {
    EXPECT_TRUE(app().dirty());
    EXPECT_NE(app().title().find('*'), std::string::npos) << app().title();
    EXPECT_TRUE(app().setup() == edited_);
    EXPECT_EQ(read(file_), on_disk_);
  }
  std::string dialog_message() { return app().item_text("save_error.message").value_or("(no Not saved dialog)"); }

  ScratchMount disk_{256 * 1024};
  fs::path file_;
  std::unique_ptr<HeadlessGui> gui_;
  rollout::Setup edited_;
  std::string on_disk_;
};

TEST_F(GuiSaveFaults, AReadOnlyFolderSaysWhyKeepsTheEditsAndSaveAsSavesElsewhere) {
  ASSERT_TRUE(disk_.set_read_only(true));
  gui_->press(kS, /*ctrl=*/true);
  gui_->frames(2);
  expect_edits_kept();
  EXPECT_NE(dialog_message().find("Read-only file system"), std::string::npos) << dialog_message();
  EXPECT_NE(dialog_message().find(file_.string()), std::string::npos) << dialog_message();

  // Not saved -> Save as... -> a path into another folder -> Save.
  const fs::path elsewhere = fs::temp_directory_path() / ("pronk_gui_elsewhere_" + std::to_string(::getpid()));
  fs::create_directories(elsewhere);
  click("save_error.save_as");
  gui_->frames(2);
  ASSERT_TRUE(app().item_centre("save_as.name").has_value()) << "the Save as dialog did not open";
  for (int i = 0; i < 12; ++i) gui_->tap(kBackspace);  // the proposed name "gait"
  gui_->type((elsewhere / "mine").string());
  // A key changes once per frame: the taps and the typing take a few hundred frames.
  gui_->frames_until_input_taken(600);
  ASSERT_EQ(gui_->pending_input(), 0u) << "the typing was not taken";
  EXPECT_EQ(app().item_text("save_as.name").value_or("(no name field)"), (elsewhere / "mine").string());
  click("save_as.save");
  gui_->frames(2);
  const fs::path saved = elsewhere / "mine.json";
  ASSERT_TRUE(fs::exists(saved)) << app().status();
  EXPECT_TRUE(preset::load(saved).setup() == edited_);
  EXPECT_FALSE(app().dirty());
  EXPECT_NE(app().title().find("mine.json"), std::string::npos) << app().title();
  EXPECT_EQ(read(file_), on_disk_);
  fs::remove_all(elsewhere);
}

TEST_F(GuiSaveFaults, AFullDiskKeepsTheEditsAndSavingWorksOnceThereIsRoom) {
  disk_.fill();
  gui_->press(kS, /*ctrl=*/true);
  gui_->frames(2);
  expect_edits_kept();
  EXPECT_NE(dialog_message().find("No space left on device"), std::string::npos) << dialog_message();
  click("save_error.ok");
  gui_->frames(2);

  // Closing with the disk still full: "Save and close" cannot save, so it does not close.
  EXPECT_FALSE(app().request_close());
  gui_->frames(2);
  click("close.save");
  gui_->frames(2);
  EXPECT_FALSE(app().should_close()) << "closed although the changes were not saved";
  expect_edits_kept();
  click("save_error.ok");

  disk_.unfill();
  gui_->press(kS, /*ctrl=*/true);
  gui_->frames(2);
  EXPECT_FALSE(app().dirty()) << app().status();
  EXPECT_TRUE(preset::load(file_).setup() == edited_);
  int files = 0;
  for (const auto& e : fs::directory_iterator(disk_.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1) << "a temporary file was left beside the preset";
}

}  // namespace
}  // namespace pronk::test
