// gui_monkey_soak [SECONDS=600] [SEED]: the GUI monkey for a long time with the optimizer
// running throughout (restarted whenever it stops), printing the resident memory every
// 30 s: the 10-minute soak of issue 14, run by hand (docs/results.md), not by CTest.
// Exit 1 if a monkey check failed.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "gui/run_state.h"
#include "headless_gui.h"
#include "monkey.h"
#include "resident_memory.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using pronk::test::resident_memory_mb;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 600.0;
  const auto seed = static_cast<std::uint32_t>(argc > 2 ? std::atol(argv[2]) : 20261217);
  const fs::path presets = fs::temp_directory_path() / ("pronk_soak_" + std::to_string(::getpid()));
  fs::remove_all(presets);
  fs::copy(fs::path(PRONK_SOURCE_DIR) / "presets", presets, fs::copy_options::recursive);
  int status = 0;
  {
    pronk::test::HeadlessGui gui(800, 500, (presets / "flying_trot.json").string());  // has free parameters
    gui.app().set_optimizer_threads(1);
    gui.frames(20);
    pronk::test::GuiMonkey monkey(gui, seed);
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    const double rss_start = resident_memory_mb();
    double rss_max = rss_start, next_report = 0;
    int restarts = 0;
    std::printf("soak: %.0f s, seed %u, resident memory at the start %.1f MB\n", seconds, seed, rss_start);
    while (elapsed() < seconds) {
      if (gui.app().optimizer_snapshot().state != pronk::gui::RunState::Running) {
        gui.app().start_optimizer();
        ++restarts;
      }
      if (!monkey.step()) break;
      const double rss = resident_memory_mb();
      rss_max = rss > rss_max ? rss : rss_max;
      if (elapsed() >= next_report) {
        std::printf("  %5.0f s  %7ld events  %6ld frames  optimizer start attempts %d  resident %.1f MB\n", elapsed(),
                    monkey.events(), gui.frame_count(), restarts, rss);
        std::fflush(stdout);
        next_report += 30;
      }
    }
    if (!monkey.failure().empty()) {
      std::printf("soak: FAILED %s\n", monkey.failure().c_str());
      status = 1;
    }
    std::printf("soak: %.0f s, %ld events, %ld frames; resident memory %.1f MB at the start, %.1f MB at the end, %.1f MB at most\n",
                elapsed(), monkey.events(), gui.frame_count(), rss_start, resident_memory_mb(), rss_max);
  }
  fs::remove_all(presets);
  return status;
}
