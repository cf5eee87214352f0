#pragma once
// The GUI in a real window: GLFW, an OpenGL 3.3 core context, Dear ImGui's GLFW and
// OpenGL3 backends, and GuiApp's frame loop. Options for automation: stop after a number
// of frames, write a screenshot of the last frame, and measure the frame rate.
#include <filesystem>
#include <string>

namespace pronk::gui {

struct GuiWindowOptions {
  std::filesystem::path preset;       // the preset file to open
  std::filesystem::path presets_dir;  // listed in the presets panel
  int width = 1280, height = 720;
  int frames = 0;                     // > 0: close after this many frames (no questions)
  std::filesystem::path screenshot;   // PNG of the last frame (needs frames > 0)
  int benchmark_frames = 0;           // > 0: measure this many frames after a warm-up, print fps, close
  bool benchmark_phases = false;      // also time each phase of a frame (waits for GL after each)
  bool shadows = true;
  bool optimize = false;              // start the optimizer at once (with the preset's settings)
  int optimizer_threads = 1;
  int optimizer_budget = 0;           // > 0: overrides the preset's roll-out budget
  // --robot (command/robot.h); empty: the opened preset's robot, else StarlETH. The robot
  // is chosen when the window opens: presets opened later run on it.
  std::string robot;
};

// Runs the window until it is closed. Returns the exit status: 0, or 1 with one sentence
// on stderr when no window can be opened (no display) or the preset cannot be read.
int run_gui_window(const GuiWindowOptions& options);

}  // namespace pronk::gui
