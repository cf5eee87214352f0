// The real window under Xvfb: `pronk gui` opens GLFW with an OpenGL 3.3 context, runs 120
// frames and writes a screenshot of the last one. Skipped (with the reason) only where
// Xvfb is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "../app/run_command.h"
#include "render/image.h"

namespace pronk::test {
namespace {

namespace fs = std::filesystem;

bool have(const char* program) {
  return run_command(std::string("command -v ") + program + " >/dev/null").status == 0;
}

TEST(GuiSmoke, OpensTheWindowUnderXvfbAndSavesAScreenshot) {
  if (!have("Xvfb") || !have("xvfb-run"))
    GTEST_SKIP() << "Xvfb is not installed (Debian package xvfb): the real window cannot be opened here";
  const fs::path dir = fs::path(PRONK_BINARY_DIR) / "test_output" / "gui_smoke";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path png = dir / "gui_1280x720.png";
  const auto r = run_command("xvfb-run -a -s '-screen 0 1280x720x24' " + pronk_exe() +
                             " gui --frames 120 --screenshot " + png.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("frame 120"), std::string::npos) << r.out;
  const render::Image img = render::read_png(png);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  // A real picture: the 3-D view in the middle has sky, ground and robot colours; the
  // side panels are the GUI's dark theme.
  std::set<int> colours;
  for (int y = 60; y < 420; y += 6)
    for (int x = 320; x < 900; x += 6) {
      const auto* p = img.pixel(x, y);
      colours.insert((p[0] >> 4) << 8 | (p[1] >> 4) << 4 | (p[2] >> 4));
    }
  EXPECT_GT(colours.size(), 40u);
  const auto* panel = img.pixel(150, 700);
  EXPECT_LT(panel[0] + panel[1] + panel[2], 3 * 80);
}

TEST(GuiSmoke, WithoutADisplayItSaysSoAndExits) {
  const auto r = run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + pronk_exe() + " gui --frames 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot open a window"), std::string::npos) << r.err;
}

TEST(GuiSmoke, BadOptionsAreOneClearSentence) {
  auto r = run_pronk("gui --size 12x5 --frames 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--size 12x5"), std::string::npos) << r.err;
  r = run_pronk("gui --preset no_such_preset --frames 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no_such_preset"), std::string::npos) << r.err;
  r = run_pronk("gui --budget -3 --frames 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--budget -3"), std::string::npos) << r.err;
  r = run_pronk("gui --screenshot x.png");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pronk::test
