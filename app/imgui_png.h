#pragma once
// A picture drawn with Dear ImGui into an OSMesa buffer, with no display: the figures of
// `pronk plot` and `pronk atlas`. `draw` runs inside one window that fills the image; the
// font is DejaVu Sans at 15 px per 800 px of height.
#include <functional>

#include "render/image.h"

namespace pronk::app {

render::Image draw_imgui_image(int width, int height, const std::function<void()>& draw);

}  // namespace pronk::app
