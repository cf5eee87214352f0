#include "render/gait_diagram.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "gait/diagram.h"
#include "render/scene_from_state.h"

namespace pronk::render {

namespace {

ImU32 rgba(const Eigen::Vector4f& c, float alpha = 1.0f) {
  return IM_COL32(int(c.x() * 255 + 0.5f), int(c.y() * 255 + 0.5f), int(c.z() * 255 + 0.5f), int(c.w() * alpha * 255 + 0.5f));
}

// Whole pixels, so that a bar's ends fall on the columns its cycle fractions name.
float snap(float x) { return std::floor(x + 0.5f); }

// Fills [a, a + length) of the cycle axis on one row, split where it passes 1.
void fill_span(ImDrawList* draw, const GaitDiagramLayout& l, double a, double length, float y0, float y1, ImU32 col) {
  a = gait::wrap01(a);
  const double b = a + length;
  auto fill = [&](double u0, double u1) {
    const float x0 = snap(l.column(u0)), x1 = snap(l.column(u1));
    if (x1 > x0) draw->AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y1), col);
  };
  if (b <= 1.0) {
    fill(a, b);
  } else {
    fill(a, 1.0);
    fill(0.0, std::min(b - 1.0, 1.0));
  }
}

}  // namespace

GaitDiagramLayout gait_diagram_layout(float x, float y, float width, float height) {
  GaitDiagramLayout l;
  l.x = x;
  l.y = y;
  l.width = width;
  l.height = height;
  l.scale = height / 150.0f;
  const float pad = 10 * l.scale;
  l.label_x = x + pad;
  l.axis_x0 = snap(x + pad + 34 * l.scale);
  l.axis_x1 = snap(x + width - pad);
  // Four rows below a title line: planned bar, measured strip, gap.
  const float top = y + pad + 20 * l.scale;
  const float row = (y + height - pad - top) / gait::kNumLegs;
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    const float r0 = top + leg * row;
    l.planned_y0[leg] = snap(r0);
    l.planned_y1[leg] = snap(r0 + 0.48f * row);
    l.measured_y0[leg] = snap(r0 + 0.56f * row);
    l.measured_y1[leg] = snap(r0 + 0.78f * row);
  }
  return l;
}

void draw_gait_diagram(ImDrawList* draw, const GaitDiagramLayout& l, const gait::ApsParams& aps,
                       const gait::GaitState& g, const gait::ContactStrip* strip) {
  const float s = l.scale;
  ImFont* font = ImGui::GetFont();
  const float text = 15.0f * s;
  draw->AddRectFilled(ImVec2(l.x, l.y), ImVec2(l.x + l.width, l.y + l.height), IM_COL32(20, 24, 30, 190), 6 * s);
  draw->AddText(font, text, ImVec2(l.label_x, l.y + 6 * s), IM_COL32(235, 238, 242, 255), "gait diagram");
  const char* legend = "bars: planned stance   strips: measured contact";
  const float legend_size = 12.0f * s;
  const ImVec2 legend_extent = font->CalcTextSizeA(legend_size, 1e9f, 0, legend);
  draw->AddText(font, legend_size, ImVec2(l.axis_x1 - legend_extent.x, l.y + 8 * s), IM_COL32(170, 176, 186, 255),
                legend);

  const auto bars = gait::stance_intervals(aps);
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    const Eigen::Vector4f& c = leg_colors()[leg];
    const float py0 = l.planned_y0[leg], py1 = l.planned_y1[leg];
    draw->AddText(font, text, ImVec2(l.label_x, 0.5f * (py0 + l.measured_y1[leg]) - 0.5f * text),
                  IM_COL32(235, 238, 242, 255), gait::kLegNames[leg]);
    draw->AddRectFilled(ImVec2(l.axis_x0, py0), ImVec2(l.axis_x1, py1), IM_COL32(60, 66, 76, 255));
    for (const gait::Interval& iv : bars[leg]) fill_span(draw, l, iv.start, iv.end - iv.start, py0, py1, rgba(c));
    if (strip) {
      const float my0 = l.measured_y0[leg], my1 = l.measured_y1[leg];
      draw->AddRectFilled(ImVec2(l.axis_x0, my0), ImVec2(l.axis_x1, my1), IM_COL32(48, 52, 60, 255));
      const auto& samples = strip->samples(leg);
      for (std::size_t i = 0; i + 1 < samples.size(); ++i)
        if (samples[i].contact)
          fill_span(draw, l, samples[i].position, samples[i + 1].advance, my0, my1, rgba(c, 0.8f));
    }
    // The cursor: where this row's clock is now.
    const float cx = snap(l.column(gait::diagram_position(aps, g, leg)));
    draw->AddRectFilled(ImVec2(cx - 1, py0 - 2 * s), ImVec2(cx + 1, l.measured_y1[leg] + 2 * s),
                        IM_COL32(255, 255, 255, 230));
  }
}

}  // namespace pronk::render
