// The GUI monkey test: a few thousand seeded random mouse and key events on the real UI
// (GuiMonkey: drags of every bar and handle, random slider values, undo/redo storms,
// the optimizer and the stress suite started and stopped, presets opened). The app must
// not crash, trip an ImGui assertion (Debian's libimgui keeps them) or show a NaN.
// PRONK_MONKEY_SEED picks another seed, PRONK_MONKEY_EVENTS another length.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "headless_gui.h"
#include "monkey.h"
#include "resident_memory.h"

namespace pronk::test {
namespace {

namespace fs = std::filesystem;

long env_or(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

TEST(GuiMonkey, ThousandsOfRandomEventsNeverCrashAssertOrShowNaN) {
  // The presets are a scratch copy: the monkey presses Save too.
  const fs::path presets = fs::temp_directory_path() / ("pronk_monkey_" + std::to_string(::getpid()));
  fs::remove_all(presets);
  fs::copy(fs::path(PRONK_SOURCE_DIR) / "presets", presets, fs::copy_options::recursive);

  const auto seed = static_cast<std::uint32_t>(env_or("PRONK_MONKEY_SEED", 20261217));
  const long events = env_or("PRONK_MONKEY_EVENTS", 3000);
  {
    // A preset with free parameters, so the optimizer can start before a preset is opened.
    HeadlessGui gui(800, 500, (presets / "flying_trot.json").string());
    gui.app().set_optimizer_threads(1);  // the other core draws the frames
    gui.frames(20);
    const double rss_start = resident_memory_mb();
    GuiMonkey monkey(gui, seed);
    while (monkey.events() < events && monkey.step()) {
    }
    monkey.settle(3000);  // the events still queued reach the UI too
    EXPECT_EQ(monkey.failure(), "") << "seed " << seed;
    EXPECT_EQ(gui.pending_input(), 0u);
    std::printf("monkey: seed %u, %ld actions, %ld events, %ld frames; resident memory %.0f MB -> %.0f MB\n", seed,
                monkey.actions(), monkey.events(), gui.frame_count(), rss_start, resident_memory_mb());
    EXPECT_GE(monkey.events(), events);
    for (const auto& [kind, n] : monkey.kinds()) std::printf("  %-16s %d\n", kind.c_str(), n);
    // What the issue asks the monkey to do happened: (with the default length every kind
    // runs a few times; a shorter PRONK_MONKEY_EVENTS may miss some).
    if (events >= 3000) {
      for (const char* kind : {"gait drag", "slider", "undo/redo storm", "optimizer", "open preset"})
        EXPECT_GT(monkey.kinds().count(kind), 0u) << kind;
      EXPECT_TRUE(monkey.saw_optimizer_running()) << "the optimizer never ran under the monkey";
    }
  }
  fs::remove_all(presets);
}

}  // namespace
}  // namespace pronk::test
