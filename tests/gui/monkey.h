#pragma once
// GuiMonkey: random, seeded input to the real GUI through HeadlessGui: clicks and drags
// anywhere, drags of the gait diagram's bars, bar ends and cycle handles, clicks on every
// named control (buttons, tabs, presets), slider drags and typed values (numbers, huge
// ones, "nan", letters), undo/redo storms, shortcuts and the wheel. After every frame it
// checks what the GUI shows for NaN and out-of-range values: the parameters, the live
// simulation's state and signals, the optimizer's and the stress suite's results, the
// texts noted for tests and ImGui's vertices. The first broken check is kept with the
// actions that led to it, so a failure can be replayed from the seed.
#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <string>

#include "headless_gui.h"

namespace pronk::test {

class GuiMonkey {
 public:
  GuiMonkey(HeadlessGui& gui, std::uint32_t seed) : gui_(gui), rng_(seed) {}

  // One random action and the frames it takes; false once a check has failed.
  bool step();
  // Frames (checked) until the events still queued are taken, at most `limit`.
  void settle(int limit);
  long events() const { return events_; }
  // How often each kind of action ran ("gait drag", "slider", ...), and whether the
  // optimizer was seen running: what the run exercised.
  const std::map<std::string, int>& kinds() const { return kinds_; }
  bool saw_optimizer_running() const { return saw_optimizer_running_; }
  long actions() const { return actions_; }
  // Empty while every check has held; else what broke, at which action, and the last
  // actions before it.
  const std::string& failure() const { return failure_; }

 private:
  // Raw input, counted.
  void move(ImVec2 p);
  void button(bool down);
  void key(int glfw_key, bool down);
  void tap(int glfw_key, bool ctrl = false, bool shift = false);
  void type(const std::string& text);
  void frames(int n);

  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  ImVec2 anywhere();

  void click_anywhere();
  void drag_anywhere();
  void wheel_anywhere();
  void drag(ImVec2 from, ImVec2 to, int steps);
  void drag_gait_diagram();
  void click_named_control();
  void use_slider();
  void undo_redo_storm();
  void shortcuts();
  void open_preset();
  void answer_dialog();
  void use_optimizer();
  void click(const std::string& id);

  void check(const std::string& what);
  void log(std::string action);

  HeadlessGui& gui_;
  std::mt19937 rng_;
  long events_ = 0, actions_ = 0, frames_ = 0;
  std::deque<std::string> recent_;
  std::string failure_;
  std::map<std::string, int> kinds_;
  bool saw_optimizer_running_ = false;
};

}  // namespace pronk::test
