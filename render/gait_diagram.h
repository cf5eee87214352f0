#pragma once
// The APS gait diagram as ImGui draws it, in the GUI's windows and in the video overlay:
// per leg (LF, RF, LH, RH, top to bottom) the planned stance bars over one cycle, and
// under each the measured contacts as a strip that a cursor rewrites as time goes by (the
// last cycle of measurements, newest just behind the cursor).
#include <array>
#include <deque>

#include "gait/aps.h"
#include "gait/legs.h"
#include "gait/schedule.h"

struct ImDrawList;

namespace pronk::render {

// Where on a leg's row (fraction of the cycle axis, [0, 1)) the gait is now. The axis is
// the one gait::stance_intervals uses: LF's touch-down at 0 for every row, the hind rows
// in hind cycles.
double diagram_position(const gait::ApsParams& aps, const gait::GaitState& gait, int leg);

// Measured contacts against the diagram's axis, over the last cycle of each row.
class ContactStrip {
 public:
  // Records the feet's measured contact at this moment of the gait.
  void add(const gait::ApsParams& aps, const gait::GaitState& gait, const std::array<bool, gait::kNumLegs>& contact);
  void clear();

  struct Sample {
    double position;     // diagram_position at the sample
    double advance;      // cycle fraction since the previous sample (0 for the oldest)
    bool contact;
  };
  // Oldest first; spans at most one cycle of the row.
  const std::deque<Sample>& samples(int leg) const { return samples_[leg]; }

 private:
  std::array<std::deque<Sample>, gait::kNumLegs> samples_;
  std::array<double, gait::kNumLegs> covered_{};  // sum of the advances of each row's samples
};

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
                       const gait::GaitState& gait, const ContactStrip* strip);

}  // namespace pronk::render
