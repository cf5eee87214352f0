#include "gui/layout.h"

#include <algorithm>

namespace pronk::gui {

Layout compute_layout(ImVec2 display, float menu, float font) {
  const float w = std::max(display.x, 640.0f), h = std::max(display.y, 400.0f);
  // Side columns in font units (about 300 and 350 px at 1280x720 with a 15 px font), but
  // never more than a quarter of the window each.
  const float left = std::min(20.0f * font, 0.25f * w);
  const float right = std::min(24.0f * font, 0.28f * w);
  const float middle = w - left - right;
  const float body = h - menu;
  const float gait = std::clamp(17.0f * font, 0.3f * body, 0.45f * body);
  const float sim = std::min(21.0f * font, 0.45f * body);
  Layout l;
  l.params = {{0, menu}, {left, body}};
  l.viewport = {{left, menu}, {middle, body - gait}};
  l.gait = {{left, menu + body - gait}, {middle, gait}};
  l.sim = {{left + middle, menu}, {right, sim}};
  l.tabs = {{left + middle, menu + sim}, {right, body - sim}};
  return l;
}

}  // namespace pronk::gui
