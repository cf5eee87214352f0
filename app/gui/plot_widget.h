#pragma once
// A small line plot for ImGui windows (Debian's Dear ImGui has no plotting add-on):
// several series against a shared x axis, horizontal limit lines, optional log-scaled y,
// drawn into the window's draw list at the cursor. Used for the joint signals (Fig. 5)
// and the optimizer's cost per roll-out (Fig. 4).
#include <imgui.h>

#include <span>
#include <string>
#include <vector>

namespace pronk::gui {

struct PlotSeries {
  std::span<const float> x, y;   // same length
  ImU32 color = IM_COL32(255, 255, 255, 255);
  const char* label = "";
  bool points = false;           // dots instead of a line
  float thickness = 1.0f;     // whole pixels draw cheapest (textured lines)
};

struct PlotLine {
  float y = 0;
  ImU32 color = IM_COL32(220, 80, 60, 200);
  const char* label = "";
};

struct PlotOptions {
  float x_min = 0, x_max = 1;      // x range shown
  bool auto_y = true;              // fit y to the data (and the limit lines)
  float y_min = 0, y_max = 1;      // used when !auto_y
  bool log_y = false;              // log10 scale; values <= 0 are not drawn
  // sign(v) log10(1 + |v|): orders of magnitude on both sides of 0, for costs that run
  // from a fall's 1000s down to a reward's negative values. Ignored with log_y.
  bool symlog_y = false;
  // Vertical grid lines with their x values below the plot (off: the time axes of the
  // GUI's live plots, which say their span in the title).
  bool x_ticks = false;
};

// Draws the plot, `size` pixels (width <= 0: the remaining width), and advances the cursor.
void line_plot(const char* title, ImVec2 size, std::span<const PlotSeries> series, std::span<const PlotLine> lines,
               const PlotOptions& options);

}  // namespace pronk::gui
