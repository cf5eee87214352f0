#pragma once
// The measured half of the gait diagram, free of drawing: where on a leg's diagram row the
// gait is now, and the last cycle of measured contacts against that axis. The live
// simulation fills a strip (with no window system, so the GUI's logic builds without GL)
// and render/gait_diagram.h draws it.
#include <array>
#include <deque>

#include "gait/aps.h"
#include "gait/legs.h"
#include "gait/schedule.h"

namespace pronk::gait {

// Where on a leg's row (fraction of the cycle axis, [0, 1)) the gait is now. The axis is
// the one stance_intervals (gait/diagram.h) uses: LF's touch-down at 0 for every row, the
// hind rows in hind cycles.
double diagram_position(const ApsParams& aps, const GaitState& gait, int leg);

// Measured contacts against the diagram's axis, over the last cycle of each row.
class ContactStrip {
 public:
  // Records the feet's measured contact at this moment of the gait.
  void add(const ApsParams& aps, const GaitState& gait, const std::array<bool, kNumLegs>& contact);
  void clear();

  struct Sample {
    double position;     // diagram_position at the sample
    double advance;      // cycle fraction since the previous sample (0 for the oldest)
    bool contact;
  };
  // Oldest first; spans at most one cycle of the row.
  const std::deque<Sample>& samples(int leg) const { return samples_[leg]; }
  // A strip holding these rows (a copy sent to another process to be drawn).
  static ContactStrip from_samples(std::array<std::deque<Sample>, kNumLegs> rows);

 private:
  std::array<std::deque<Sample>, kNumLegs> samples_;
  std::array<double, kNumLegs> covered_{};  // sum of the advances of each row's samples
};

}  // namespace pronk::gait
