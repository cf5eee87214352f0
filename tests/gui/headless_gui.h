#pragma once
// HeadlessGui: the real GUI (GuiApp, the same frame function the window runs) in an
// OSMesa context with no window system, fed raw input events as the window's GLFW
// callbacks receive them (pointer moves, button and key presses and releases with GLFW's
// codes, characters), any number of them before a frame. They go through the window's
// own InputQueue, which hands them to Dear ImGui 1.86 a frame at a time. Every frame is
// rendered: the 3-D view, ImGui's draw data, into the OSMesa buffer.
#include <imgui.h>

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "gui/draw_data_merge.h"
#include "gui/gui_app.h"
#include "gui/input_queue.h"
#include "model/robot_model.h"
#include "render/image.h"
#include "render/offscreen_context.h"

namespace pronk::test {

class HeadlessGui {
 public:
  // Opens presets/<preset>.json of the source tree (or a path).
  HeadlessGui(int width, int height, const std::string& preset = "walking_trot");
  ~HeadlessGui();

  // One frame of `dt` wall seconds: the queued events the frame may take, the UI, then
  // the simulation's advance by dt (as the window's loop does).
  void frame(double dt = kDt);
  void frames(int n, double dt = kDt);

  // Raw events, queued in order as the window's callbacks queue them.
  void move_mouse(ImVec2 p) { input_.mouse_pos(p.x, p.y); }
  void mouse_button(int button, bool down) { input_.mouse_button(button, down); }
  void key(int glfw_key, bool down) { input_.key(glfw_key, down); }
  void character(unsigned int c) { input_.character(c); }
  void wheel(float dy) { input_.wheel(0.0f, dy); }
  // Left Ctrl and left Shift down or up.
  void modifiers(bool ctrl, bool shift);
  // A quick tap, all queued before one frame as `xdotool key ctrl+s` delivers it: the
  // modifiers down, the key down and up, the modifiers up.
  void tap(int glfw_key, bool ctrl = false, bool shift = false);
  // Typing `text` (digits, letters, '.', '-', '_', '/'), queued before one frame: for each
  // character its key down, the character, its key up, as GLFW reports them.
  void type(std::string_view text);
  // Events queued and not yet taken by a frame.
  std::size_t pending_input() const { return input_.pending(); }
  // Frames until every queued event is taken (at most `limit`); returns how many ran.
  int frames_until_input_taken(int limit = 60);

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
  gui::InputQueue input_;
  long frames_ = 0;
};

}  // namespace pronk::test
