#pragma once
// What `pronk render` does once its options are parsed: check them all, then roll the
// preset out (or stand the robot) and write the video, snapshot and contact sheet through
// OSMesa. The CLI (cli_render.cpp) and the Python module's pronk.render() both call
// run_render, so they accept the same options with the same messages.
#include <atomic>
#include <optional>
#include <string>

#include "preset/preset.h"

namespace pronk::app {

struct RenderOptions {
  std::string preset;
  double seconds = 5.0;
  std::string out, snapshot, contact_sheet;
  std::string size = "1280x720";
  int fps = 30;
  std::string camera = "three-quarter";
  std::optional<double> snapshot_time_s;
  int sheet_frames = 12, sheet_columns = 4, sheet_tile_width = 320;
  bool no_shadows = false, no_overlay = false, forces = false, trails = false, quiet = false, standing = false;
  int msaa = 0, snapshot_msaa = 4, crf = 20;
  // x264's speed preset; empty: pronk's default, veryfast with subpixel refinement 1 (on
  // pronk's videos the same PSNR as veryfast, 42.8 dB against a lossless encode, for 8 %
  // less CPU and a 9 % larger file; it keeps 1280x720 above 60 frames/s on two cores).
  std::string x264_preset;
  int threads = 0;     // --threads: frames drawn at once, each on its own OSMesa context; 0: one per core
  std::string robot;   // --robot (command/robot.h); empty: the preset's, else StarlETH
  std::string engine;  // --engine (command/engine.h); empty: the preset's, else Bullet
};

// What was written.
struct RenderSummary {
  int frames = 0;
  int width = 0, height = 0;
  int snapshot_frame = -1;     // -1: no snapshot
  double wall_s = 0.0;         // rendering, encoding and simulating
  double simulation_s = 0.0;   // of which simulating
};

// Throws command::CommandError with the message the CLI prints after "pronk render: ".
// `stop` set (Ctrl-C) ends the run between frames without any output file. Progress goes
// to stderr and a summary to stdout unless opt.quiet. `loaded`, if given, is rendered
// instead of the file opt.preset (the Python module's edited presets; opt.preset then
// only names it).
RenderSummary run_render(const RenderOptions& opt, const std::atomic<bool>& stop,
                         const preset::Preset* loaded = nullptr);

}  // namespace pronk::app
