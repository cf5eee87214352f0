// The plots tab's Export CSV through the real UI: the window of signals the plots show
// goes to a CSV with the telemetry's column names, one row per sample; a folder that does
// not exist gives a message in the tab and no file.
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "headless_gui.h"
#include "render/image.h"

namespace pronk::test {

TEST(GuiPlotsExport, WritesTheSignalWindowAndReportsABadFolder) {
  HeadlessGui gui(1024, 640, "walking_trot");
  gui.frames(120);   // 2 s of live simulation at the harness' frame time
  auto tab = gui.app().item_centre("tab.plots");
  ASSERT_TRUE(tab);
  gui.click(*tab);
  ASSERT_TRUE(gui.app().item_centre("plots.export")) << "the plots tab did not open";
  {   // for people: the tab with its six plots
    gui.frames(30);
    const auto out = std::filesystem::path(PRONK_BINARY_DIR) / "test_output";
    std::filesystem::create_directories(out);
    render::write_png(gui.pixels(), out / "gui_plots.png");
  }

  const auto dir = std::filesystem::temp_directory_path() / ("pronk_plots_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  gui.app().plots_export_path() = dir / "plots.csv";
  const std::size_t samples = gui.app().live().signals().samples().size();
  ASSERT_GT(samples, 50u);
  gui.click(*gui.app().item_centre("plots.export"));
  std::ifstream in(dir / "plots.csv");
  std::string header, row;
  ASSERT_TRUE(std::getline(in, header));
  for (const char* name : {"time_s", "LF_HFE_tau_desired_nm", "RH_KFE_power_w", "true_base_pos_z_m", "LH_contact",
                           "RF_friction_use"})
    EXPECT_NE(header.find(name), std::string::npos) << name;
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  EXPECT_EQ(columns, 1 + 12 * 4 + 2 + 4 + 4);
  std::size_t rows = 0;
  // The last four columns: each foot's |F_t| / F_n, 0 in swing, some friction in stance,
  // never above what Bullet's friction pyramid on the 0.8 ground can give (0.8 sqrt 2).
  double most_friction = 0.0;
  bool some_unloaded = false;
  while (std::getline(in, row)) {
    ++rows;
    EXPECT_EQ(std::count(row.begin(), row.end(), ',') + 1, columns);
    std::stringstream cells(row);
    std::string cell;
    for (long c = 0; std::getline(cells, cell, ','); ++c) {
      if (c < columns - 4) continue;
      const double use = std::stod(cell);
      EXPECT_GE(use, 0.0);
      EXPECT_LE(use, 0.8 * std::sqrt(2.0) + 1e-6);
      most_friction = std::max(most_friction, use);
      some_unloaded |= use == 0.0;
    }
  }
  EXPECT_GT(most_friction, 0.01);
  EXPECT_TRUE(some_unloaded);
  // The window at the click: the click's frames move it on by a few samples.
  EXPECT_NEAR(static_cast<double>(rows), static_cast<double>(samples), 4.0);
  gui.frame();
  const auto msg = gui.app().item_text("plots.export_message");
  ASSERT_TRUE(msg);
  EXPECT_NE(msg->find("wrote"), std::string::npos) << *msg;

  gui.app().plots_export_path() = dir / "missing" / "plots.csv";
  gui.click(*gui.app().item_centre("plots.export"));
  gui.frame();
  const auto err = gui.app().item_text("plots.export_message");
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("export failed"), std::string::npos) << *err;
  EXPECT_NE(err->find("missing"), std::string::npos) << *err;
  EXPECT_FALSE(std::filesystem::exists(dir / "missing" / "plots.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace pronk::test
