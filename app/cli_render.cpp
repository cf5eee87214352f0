// `pronk render --preset P ...`: headless video, snapshot and contact sheet through
// OSMesa. Needs no display. Every output is written under a temporary name and renamed
// when complete, so a failed or interrupted run leaves no partial file.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "command/error.h"
#include "commands.h"
#include "render_job.h"

namespace pronk::app {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

int run_render_cli(const RenderOptions& opt) {
  // Ctrl-C or a kill stops the run between frames, so that the outputs' destructors
  // remove their temporary files.
  g_interrupted = false;
  auto old_int = std::signal(SIGINT, on_interrupt);
  auto old_term = std::signal(SIGTERM, on_interrupt);
  struct RestoreSignals {
    void (*i)(int);
    void (*t)(int);
    ~RestoreSignals() {
      std::signal(SIGINT, i);
      std::signal(SIGTERM, t);
    }
  } restore{old_int, old_term};
  try {
    run_render(opt, g_interrupted);
  } catch (const command::CommandError& e) {
    std::fprintf(stderr, "pronk render: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  auto* cmd = app.add_subcommand("render", "Render a preset's robot headless (OSMesa) to MP4, PNG or a contact sheet");
  cmd->add_option("--preset", opt->preset, "Preset file (or the name of one in presets/)")->required();
  cmd->add_option("--seconds", opt->seconds, "Length of the run [s] (default 5)");
  cmd->add_option("--out", opt->out, "MP4 video to write (H.264, yuv420p)");
  cmd->add_option("--size", opt->size, "Frame size WIDTHxHEIGHT (default 1280x720; even for video)");
  cmd->add_option("--fps", opt->fps, "Frames per second (default 30)");
  cmd->add_option("--snapshot", opt->snapshot, "PNG of one frame (the last, or --snapshot-time)");
  cmd->add_option("--snapshot-time", opt->snapshot_time_s, "Time of the snapshot frame [s]");
  cmd->add_option("--contact-sheet", opt->contact_sheet, "PNG with --sheet-frames frames of the run in a grid");
  cmd->add_option("--sheet-frames", opt->sheet_frames, "Frames on the contact sheet (default 12)");
  cmd->add_option("--sheet-columns", opt->sheet_columns, "Columns of the contact sheet (default 4)");
  cmd->add_option("--camera", opt->camera,
                  "three-quarter (default), side, front, top, or DIST,AZ,EL (m, deg from +x, deg up)");
  cmd->add_flag("--forces", opt->forces, "Draw contact-force arrows at the feet");
  cmd->add_flag("--trails", opt->trails, "Draw the feet's trails over the last 1.5 s");
  cmd->add_flag("--no-overlay", opt->no_overlay, "No text or gait diagram over the frames");
  cmd->add_flag("--no-shadows", opt->no_shadows, "No shadow map");
  cmd->add_option("--msaa", opt->msaa, "Multisampled edges for the video frames, 0 for none (default 0: fastest)");
  cmd->add_option("--snapshot-msaa", opt->snapshot_msaa, "Multisampled edges for the --snapshot frame (default 4)");
  cmd->add_flag("--standing", opt->standing, "Show the robot standing under a joint PD instead of the roll-out");
  cmd->add_option("--crf", opt->crf, "x264 quality, lower is better (default 20)");
  cmd->add_option("--x264", opt->x264_preset, "x264 speed preset (default: veryfast with subpixel refinement 1; ultrafast encodes faster, 4x larger)");
  cmd->add_option("--threads", opt->threads, "Frames drawn at once, each by its own thread and OSMesa context (default 0: one per core)");
  cmd->add_flag("--quiet", opt->quiet, "No progress or summary");
  add_robot_option(cmd, opt->robot);
  add_engine_option(cmd, opt->engine);
  cmd->callback([opt] { set_exit_status(run_render_cli(*opt)); });
}

}  // namespace pronk::app
