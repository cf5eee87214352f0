#pragma once
// The GUI's fixed windows: placed and sized by the layout every frame, not movable.
#include <imgui.h>

#include "gui/layout.h"

namespace pronk::gui {

inline bool begin_fixed_window(const char* name, const Rect& r, ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowPos(r.pos);
  ImGui::SetNextWindowSize(r.size);
  return ImGui::Begin(name, nullptr,
                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus | extra);
}

}  // namespace pronk::gui
