#pragma once
// The APS gait diagram as ImGui draws it, in the GUI's windows and in the video overlay:
// per leg (LF, RF, LH, RH, top to bottom) the planned stance bars over one cycle, and
// under each the measured contacts as a strip that a cursor rewrites as time goes by (the
// last cycle of measurements, newest just behind the cursor; gait/contact_strip.h).
#include <array>

#include "gait/aps.h"
#include "gait/contact_strip.h"
#include "gait/legs.h"
#include "gait/schedule.h"

struct ImDrawList;

namespace pronk::render {

// Pixel layout of a diagram of a given size; rows top to bottom LF, RF, LH, RH.
struct GaitDiagramLayout {
  float x = 0, y = 0, width = 0, height = 0;  // the whole panel
  float axis_x0 = 0, axis_x1 = 0;             // cycle fraction 0 and 1 map to these x
  std::array<float, gait::kNumLegs> planned_y0{}, planned_y1{};   // planned bar rows
  std::array<float, gait::kNumLegs> measured_y0{}, measured_y1{}; // measured strip rows
  float label_x = 0;
  float scale = 1;  // text and line size relative to 720p

  float column(double fraction) const { return axis_x0 + float(fraction) * (axis_x1 - axis_x0); }
};

GaitDiagramLayout gait_diagram_layout(float x, float y, float width, float height);

// Draws the panel of `layout` into `draw`. `strip` may be null (no measured rows drawn).
void draw_gait_diagram(ImDrawList* draw, const GaitDiagramLayout& layout, const gait::ApsParams& aps,
                       const gait::GaitState& gait, const gait::ContactStrip* strip);

}  // namespace pronk::render
