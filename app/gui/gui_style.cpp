#include "gui/gui_style.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace pronk::gui {

namespace {
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

float font_size_for(int height) {
  return std::round(std::clamp(15.0f * std::pow(float(height) / 720.0f, 0.6f), 13.0f, 26.0f));
}

void setup_style(float font_px) {
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; nothing to remember between runs
  io.LogFilename = nullptr;
  io.Fonts->Clear();
  std::error_code ec;
  ImFont* font = nullptr;
  // Glyphs baked 1:1 and placed on whole pixels, so the atlas can be sampled unfiltered
  // (use_nearest_font_filter: cheaper on llvmpipe).
  ImFontConfig config;
  config.OversampleH = 1;
  config.OversampleV = 1;
  config.PixelSnapH = true;
  if (std::filesystem::exists(kFontPath, ec)) font = io.Fonts->AddFontFromFileTTF(kFontPath, font_px, &config);
  if (!font) {
    config.SizePixels = std::round(font_px * 0.9f);
    io.Fonts->AddFontDefault(&config);
  }
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  const float k = font_px / 15.0f;
  // Square corners and no anti-aliased fills: a rectangle is then two triangles instead of
  // a fan with a fringe, which takes llvmpipe 3 to 5 ms of CPU less per 720p frame.
  // Lines stay anti-aliased (the plots).
  s.WindowRounding = 0.0f;
  s.FrameRounding = 0.0f;
  s.GrabRounding = 0.0f;
  s.TabRounding = 0.0f;
  s.ChildRounding = 0.0f;
  s.PopupRounding = 0.0f;
  s.ScrollbarRounding = 0.0f;
  s.AntiAliasedFill = false;
  s.WindowBorderSize = 1.0f;
  s.WindowPadding = ImVec2(7 * k, 6 * k);
  s.FramePadding = ImVec2(5 * k, 2.5f * k);
  s.ItemSpacing = ImVec2(6 * k, 4 * k);
  s.ItemInnerSpacing = ImVec2(4 * k, 3 * k);
  s.IndentSpacing = 14 * k;
  s.ScrollbarSize = 12 * k;
  s.GrabMinSize = 9 * k;
  ImVec4* c = s.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.115f, 0.135f, 1.0f);
  c[ImGuiCol_ChildBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.0f);
  c[ImGuiCol_TitleBg] = ImVec4(0.14f, 0.16f, 0.20f, 1.0f);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.17f, 0.22f, 0.30f, 1.0f);
  c[ImGuiCol_MenuBarBg] = ImVec4(0.13f, 0.14f, 0.17f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.27f, 0.38f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.26f, 0.36f, 0.50f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.17f, 0.19f, 0.23f, 1.0f);
}

}  // namespace pronk::gui
