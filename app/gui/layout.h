#pragma once
// Where the GUI's fixed windows go (Debian's Dear ImGui 1.86 has no docking): a menu bar,
// the parameters on the left, the simulation controls and the plots/optimizer tabs on the
// right, the 3-D viewport in the middle with the gait diagram editor under it. Sizes
// follow the font, so 1280x720 and 1920x1080 keep the same proportions.
#include <imgui.h>

namespace pronk::gui {

struct Rect {
  ImVec2 pos, size;
};

struct Layout {
  Rect params, viewport, gait, sim, tabs;
};

// `menu_height` is the main menu bar's height; `font` the font size in pixels.
Layout compute_layout(ImVec2 display, float menu_height, float font);

}  // namespace pronk::gui
