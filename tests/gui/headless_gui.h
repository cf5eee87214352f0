#pragma once
// HeadlessGui: the real GUI (GuiApp, the same frame function the window runs) in an
// OSMesa context with no window system, fed synthetic mouse and key input through
// ImGuiIO as Dear ImGui 1.86 takes it (MousePos, MouseDown[], KeysDown[] and the
// modifier flags: the AddMousePosEvent family arrived in 1.87). Every frame is rendered:
// the 3-D view, ImGui's draw data, into the OSMesa buffer.
#include <imgui.h>

#include <memory>
#include <string>

#include "gui/draw_data_merge.h"
#include "gui/gui_app.h"
#include "model/robot_model.h"
#include "render/image.h"
#include "render/offscreen_context.h"

namespace pronk::test {

class HeadlessGui {
 public:
  // Opens presets/<preset>.json of the source tree (or a path).
  HeadlessGui(int width, int height, const std::string& preset = "walking_trot");
  ~HeadlessGui();

  // One frame of `dt` wall seconds with the input as it is now (the UI, then the
  // simulation's advance by dt, as the window's loop does).
  void frame(double dt = kDt);
  void frames(int n, double dt = kDt);

  void move_mouse(ImVec2 p) { mouse_ = p; }
  void mouse_button(int button, bool down) { buttons_[button] = down; }
  void key(int key, bool down) { keys_down_[key] = down; }
  void modifiers(bool ctrl, bool shift) {
    ctrl_ = ctrl;
    shift_ = shift;
  }
  // Moves to `p`, presses and releases the left button (three frames).
  void click(ImVec2 p);
  // Key down for a frame, then up for a frame, with the modifiers held throughout.
  void press(int key, bool ctrl = false, bool shift = false);
  // Left-button drag from `from` to `to` in `steps` moves, a frame each, then release.
  // Returns the simulated time at each frame of the drag (press to release).
  std::vector<double> drag(ImVec2 from, ImVec2 to, int steps = 8, int button = 0);

  gui::GuiApp& app() { return *app_; }
  render::Image pixels() { return context_.read_pixels(); }
  int width() const { return width_; }
  int height() const { return height_; }
  long frame_count() const { return frames_; }

  static constexpr double kDt = 1.0 / 30.0;

 private:
  int width_, height_;
  render::OffscreenContext context_;
  model::RobotModel model_;
  ImGuiContext* imgui_ = nullptr;
  std::unique_ptr<gui::DrawDataMerger> merger_;
  std::unique_ptr<gui::GuiApp> app_;
  ImVec2 mouse_{-1, -1};
  bool buttons_[5] = {};
  bool keys_down_[512] = {};
  bool ctrl_ = false, shift_ = false;
  long frames_ = 0;
};

}  // namespace pronk::test
