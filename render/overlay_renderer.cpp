#include "render/overlay_renderer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>

namespace pronk::render {

namespace {

// A clean sans-serif when the system has it (fonts-dejavu-core); ImGui's own bitmap font
// otherwise, which reads fine but looks coarse at video sizes.
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kBoldFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

float frame_scale(int height) { return std::max(0.4f, float(height) / 720.0f); }

// ImGui's current context is one process-wide pointer (Debian's libimgui has no
// thread-local one), so overlays drawing on several threads (FrameWorkers) take turns.
std::recursive_mutex& imgui_turn() {
  static std::recursive_mutex m;
  return m;
}

// Restores the ImGui context that was current before, so the GUI's own context survives;
// holds the ImGui turn meanwhile.
struct ContextSwitch {
  std::lock_guard<std::recursive_mutex> turn{imgui_turn()};
  ImGuiContext* previous;
  explicit ContextSwitch(ImGuiContext* c) : previous(ImGui::GetCurrentContext()) { ImGui::SetCurrentContext(c); }
  ~ContextSwitch() { ImGui::SetCurrentContext(previous); }
};

}  // namespace

struct OverlayRenderer::Impl {
  ImGuiContext* context = nullptr;
  ImFont* text_font = nullptr;
  ImFont* title_font = nullptr;
  bool backend = false;
};

OverlayRenderer::OverlayRenderer(int frame_height) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  std::lock_guard turn(imgui_turn());
  ImGuiContext* previous = ImGui::GetCurrentContext();
  d.context = ImGui::CreateContext();
  ContextSwitch use(d.context);
  (void)previous;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // headless frames must not leave an imgui.ini behind
  io.LogFilename = nullptr;
  const float s = frame_scale(frame_height);
  std::error_code ec;
  if (std::filesystem::exists(kFontPath, ec)) {
    d.text_font = io.Fonts->AddFontFromFileTTF(kFontPath, std::round(15.0f * s));
    const char* bold = std::filesystem::exists(kBoldFontPath, ec) ? kBoldFontPath : kFontPath;
    d.title_font = io.Fonts->AddFontFromFileTTF(bold, std::round(26.0f * s));
  }
  if (!d.text_font || !d.title_font) {
    io.Fonts->Clear();
    ImFontConfig config;
    config.SizePixels = std::round(13.0f * s);
    d.text_font = io.Fonts->AddFontDefault(&config);
    config.SizePixels = std::round(26.0f * s);
    d.title_font = io.Fonts->AddFontDefault(&config);
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(d.context);
    d.context = nullptr;
    throw RenderError("Dear ImGui's OpenGL3 backend could not start on this context");
  }
  d.backend = true;
}

OverlayRenderer::~OverlayRenderer() {
  Impl& d = *impl_;
  if (!d.context) return;
  std::lock_guard turn(imgui_turn());
  {
    ContextSwitch use(d.context);
    if (d.backend) ImGui_ImplOpenGL3_Shutdown();
  }
  ImGuiContext* current = ImGui::GetCurrentContext();
  ImGui::DestroyContext(d.context);
  if (current != d.context) ImGui::SetCurrentContext(current);
}

GaitDiagramLayout OverlayRenderer::diagram_layout(int width, int height) {
  const float s = frame_scale(height);
  const float w = std::min(float(width) - 24 * s, 470.0f * s), h = 150.0f * s;
  return gait_diagram_layout(std::floor(12 * s), std::floor(float(height) - h - 12 * s), std::floor(w), std::floor(h));
}

void OverlayRenderer::draw(const OverlayInfo& info, int width, int height) {
  if (width < 1 || height < 1) throw RenderError("cannot draw an overlay on a frame of " + std::to_string(width) + "x" +
                                                 std::to_string(height) + " pixels");
  Impl& d = *impl_;
  ContextSwitch use(d.context);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 30.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const float s = frame_scale(height);

  // Top left: the gait's name, then time and speed on a translucent plate.
  char line[160];
  std::snprintf(line, sizeof line, "t %6.2f s     v %5.2f m/s", info.time_s, info.speed_mps);
  const ImVec2 title_size = d.title_font->CalcTextSizeA(d.title_font->FontSize, 1e9f, 0, info.title.c_str());
  const ImVec2 line_size = d.text_font->CalcTextSizeA(d.text_font->FontSize, 1e9f, 0, line);
  const ImVec2 sub_size = info.subtitle.empty()
                              ? ImVec2(0, 0)
                              : d.text_font->CalcTextSizeA(d.text_font->FontSize, 1e9f, 0, info.subtitle.c_str());
  const float pad = 10 * s, x0 = 12 * s, y0 = 12 * s;
  const float plate_w = std::max({title_size.x, line_size.x, sub_size.x}) + 2 * pad;
  const float plate_h = title_size.y + line_size.y + (info.subtitle.empty() ? 0 : sub_size.y + 2 * s) + 2 * pad + 4 * s;
  draw->AddRectFilled(ImVec2(x0, y0), ImVec2(x0 + plate_w, y0 + plate_h), IM_COL32(20, 24, 30, 190), 6 * s);
  float y = y0 + pad;
  draw->AddText(d.title_font, d.title_font->FontSize, ImVec2(x0 + pad, y), IM_COL32(255, 255, 255, 255),
                info.title.c_str());
  y += title_size.y + 4 * s;
  if (!info.subtitle.empty()) {
    draw->AddText(d.text_font, d.text_font->FontSize, ImVec2(x0 + pad, y), IM_COL32(250, 190, 120, 255),
                  info.subtitle.c_str());
    y += sub_size.y + 2 * s;
  }
  draw->AddText(d.text_font, d.text_font->FontSize, ImVec2(x0 + pad, y), IM_COL32(225, 230, 236, 255), line);

  if (info.diagram) draw_gait_diagram(draw, diagram_layout(width, height), info.aps, info.gait, info.strip);

  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace pronk::render
