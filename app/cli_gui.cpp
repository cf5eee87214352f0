// `pronk gui [--preset P]` (and `pronk` alone): the interactive window. The automation
// options (--frames, --screenshot, --benchmark-frames) serve the Xvfb smoke test and the
// frame-rate figures in docs/results.md.
#include <cstdio>
#include <filesystem>
#include <string>

#include "commands.h"
#include "gui/gui_window.h"

namespace pronk::app {
namespace {

namespace fs = std::filesystem;

struct GuiArgs {
  std::string preset = "walking_trot";
  std::string robot;
  std::string size = "1280x720";
  int frames = 0;
  std::string screenshot;
  int benchmark_frames = 0;
  bool benchmark_phases = false;
  bool no_shadows = false;
  bool optimize = false;
  int threads = 1;
  int budget = 0;
};

// A preset file, or the name of one in presets/ of the source tree ("trot").
fs::path resolve_preset(const std::string& arg) {
  fs::path path(arg);
  std::error_code ec;
  if (!fs::exists(path, ec) && path.extension().empty() && !path.has_parent_path())
    path = fs::path(PRONK_SOURCE_DIR) / "presets" / (arg + ".json");
  return path;
}

int run(const GuiArgs& a) {
  gui::GuiWindowOptions o;
  o.preset = resolve_preset(a.preset);
  std::error_code ec;
  if (!fs::is_regular_file(o.preset, ec)) {
    std::fprintf(stderr, "pronk gui: --preset %s: no preset file %s\n", a.preset.c_str(), o.preset.string().c_str());
    return 1;
  }
  o.presets_dir = o.preset.parent_path().empty() ? fs::path(".") : o.preset.parent_path();
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(a.size.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 640 || h < 400 || w > 8192 ||
      h > 8192) {
    std::fprintf(stderr, "pronk gui: --size %s: expected WIDTHxHEIGHT from 640x400 to 8192x8192\n", a.size.c_str());
    return 1;
  }
  o.width = w;
  o.height = h;
  if (a.frames < 0 || a.benchmark_frames < 0) {
    std::fprintf(stderr, "pronk gui: --frames and --benchmark-frames must be 0 or more\n");
    return 1;
  }
  if (!a.screenshot.empty() && a.frames == 0 && a.benchmark_frames == 0) {
    std::fprintf(stderr, "pronk gui: --screenshot needs --frames N (the screenshot is of the last frame)\n");
    return 1;
  }
  if (a.budget < 0) {
    std::fprintf(stderr, "pronk gui: --budget %d: expected a number of roll-outs >= 1 (0: the preset's)\n", a.budget);
    return 1;
  }
  if (a.threads < 1 || a.threads > 256) {
    std::fprintf(stderr, "pronk gui: --threads %d: expected 1 to 256\n", a.threads);
    return 1;
  }
  o.frames = a.frames;
  o.screenshot = a.screenshot;
  o.benchmark_frames = a.benchmark_frames;
  o.benchmark_phases = a.benchmark_phases;
  o.shadows = !a.no_shadows;
  o.optimize = a.optimize;
  o.optimizer_threads = a.threads;
  o.optimizer_budget = a.budget;
  o.robot = a.robot;
  return gui::run_gui_window(o);
}

}  // namespace

void add_gui_command(CLI::App& app) {
  auto args = std::make_shared<GuiArgs>();
  CLI::App* cmd = app.add_subcommand("gui", "the interactive window (also what `pronk` alone opens)");
  cmd->add_option("--preset", args->preset, "preset file or name in presets/ (default walking_trot)");
  add_robot_option(cmd, args->robot);
  cmd->add_option("--size", args->size, "window size WIDTHxHEIGHT (default 1280x720)");
  cmd->add_option("--frames", args->frames, "close after N frames (for scripts)");
  cmd->add_option("--screenshot", args->screenshot, "write the last frame as a PNG (with --frames)");
  cmd->add_option("--benchmark-frames", args->benchmark_frames,
                  "measure N frames after 60 warm-up frames, print the frame rate, close");
  cmd->add_flag("--benchmark-phases", args->benchmark_phases,
               "with --benchmark-frames: also time each phase of a frame (waiting for GL after each)");
  cmd->add_flag("--no-shadows", args->no_shadows, "no sun shadows in the viewport (View menu: Shadows)");
  cmd->add_flag("--optimize", args->optimize, "start the optimizer at once with the preset's settings");
  cmd->add_option("--threads", args->threads, "optimizer worker threads (default 1)");
  cmd->add_option("--budget", args->budget, "optimizer roll-out budget (default: the preset's)");
  cmd->callback([args]() { set_exit_status(run(*args)); });
}

int run_gui_default() { return run(GuiArgs{}); }

}  // namespace pronk::app
