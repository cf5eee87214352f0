#pragma once
// The GUI's fixed windows: placed and sized by the layout every frame, not movable. They
// tile the screen, so they draw no background of their own: the framebuffer is cleared
// to the theme's window colour instead (clear_color()), which llvmpipe does for free
// where filling the same pixels costs several milliseconds a frame.
#include <imgui.h>

#include "gui/layout.h"

namespace pronk::gui {

inline bool begin_fixed_window(const char* name, const Rect& r, ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowBgAlpha(0.0f);
  ImGui::SetNextWindowPos(r.pos);
  ImGui::SetNextWindowSize(r.size);
  return ImGui::Begin(name, nullptr,
                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus | extra);
}

// What the host clears the framebuffer to before drawing the GUI.
inline ImVec4 clear_color() { return ImGui::GetStyle().Colors[ImGuiCol_WindowBg]; }

}  // namespace pronk::gui
