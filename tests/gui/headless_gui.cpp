#include "headless_gui.h"

#include <glad/gl.h>
#include <imgui_impl_opengl3.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "gui/gui_style.h"
#include "gui/imgui_input.h"
#include "gui/keys.h"
#include "gui/window_frame.h"
#include "preset/preset.h"

namespace pronk::test {

namespace fs = std::filesystem;

HeadlessGui::HeadlessGui(int width, int height, const std::string& preset)
    : width_(width), height_(height), context_(width, height), model_(model::RobotModel::load_default()) {
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);
  gui::setup_style(gui::font_size_for(height));
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  // The keys ImGui's text fields and popups read, at GLFW's codes as the window's
  // backend maps them.
  io.KeyMap[ImGuiKey_Tab] = gui::keys::kTab;
  io.KeyMap[ImGuiKey_Backspace] = gui::keys::kBackspace;
  io.KeyMap[ImGuiKey_Enter] = gui::keys::kEnter;
  io.KeyMap[ImGuiKey_Escape] = gui::keys::kEscape;
  io.KeyMap[ImGuiKey_KeyPadEnter] = gui::keys::kKeypadEnter;
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) throw std::runtime_error("ImGui's OpenGL3 backend did not start");
  merger_ = std::make_unique<gui::DrawDataMerger>();
  fs::path path(preset);
  if (path.extension() != ".json") path = fs::path(PRONK_SOURCE_DIR) / "presets" / (preset + ".json");
  preset::Preset p = preset::load(path);
  if (p.name.empty()) p.name = path.stem().string();
  app_ = std::make_unique<gui::GuiApp>(model_, p, path, path.parent_path());
}

HeadlessGui::~HeadlessGui() {
  app_.reset();
  merger_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(imgui_);
}

void HeadlessGui::frame(double dt) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width_), float(height_));
  io.DeltaTime = float(dt);
  gui::feed_imgui(input_.drain(), io);
  ImGui_ImplOpenGL3_NewFrame();
  if (frames_ == 0) gui::use_nearest_font_filter();
  ImGui::NewFrame();
  app_->frame(dt);
  app_->render_scene();
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width_, height_);
  const ImVec4 bg = gui::clear_color();
  glClearColor(bg.x, bg.y, bg.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  app_->present_scene(height_);
  ImGui_ImplOpenGL3_RenderDrawData(merger_->merge(ImGui::GetDrawData()));
  glFlush();
  app_->advance(dt);  // as the window does: the physics while GL finishes the frame
  glFinish();
  ++frames_;
}

void HeadlessGui::frames(int n, double dt) {
  for (int i = 0; i < n; ++i) frame(dt);
}

int HeadlessGui::frames_until_input_taken(int limit) {
  int n = 0;
  while (input_.pending() > 0 && n < limit) {
    frame();
    ++n;
  }
  return n;
}

void HeadlessGui::modifiers(bool ctrl, bool shift) {
  key(gui::keys::kLeftControl, ctrl);
  key(gui::keys::kLeftShift, shift);
}

void HeadlessGui::tap(int k, bool ctrl, bool shift) {
  modifiers(ctrl, shift);
  key(k, true);
  key(k, false);
  modifiers(false, false);
}

void HeadlessGui::type(std::string_view text) {
  for (char c : text) {
    int k = -1;
    if (c >= '0' && c <= '9') k = gui::keys::k0 + (c - '0');
    else if (c == '.') k = gui::keys::kPeriod;
    else if (c == '-' || c == '_') k = 45;  // GLFW_KEY_MINUS ('_' is its shifted character)
    else if (c == '/') k = 47;              // GLFW_KEY_SLASH
    else if (c >= 'a' && c <= 'z') k = 'A' + (c - 'a');  // GLFW's letter codes are ASCII capitals
    else throw std::invalid_argument(std::string("HeadlessGui::type: no key for '") + c + "'");
    key(k, true);
    character(static_cast<unsigned char>(c));
    key(k, false);
  }
}

void HeadlessGui::click(ImVec2 p) {
  move_mouse(p);
  frame();
  mouse_button(0, true);
  frame();
  mouse_button(0, false);
  frame();
}

void HeadlessGui::press(int k, bool ctrl, bool shift) {
  modifiers(ctrl, shift);
  frame();
  key(k, true);
  frame();
  key(k, false);
  frame();
  modifiers(false, false);
  frame();
}

std::vector<double> HeadlessGui::drag(ImVec2 from, ImVec2 to, int steps, int button) {
  std::vector<double> times;
  move_mouse(from);
  frame();
  mouse_button(button, true);
  frame();
  times.push_back(app_->live().time_s());
  for (int i = 1; i <= steps; ++i) {
    const float a = float(i) / steps;
    move_mouse(ImVec2(from.x + a * (to.x - from.x), from.y + a * (to.y - from.y)));
    frame();
    times.push_back(app_->live().time_s());
  }
  mouse_button(button, false);
  frame();
  times.push_back(app_->live().time_s());
  frame();
  return times;
}

}  // namespace pronk::test
