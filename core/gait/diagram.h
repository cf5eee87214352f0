#pragma once
// What the gait diagram shows and the figures derived from it: each leg's stance bars
// within one cycle (for the GUI and the video overlay), the number of legs in planned
// stance over time, and the flight phases (no leg in planned stance).
#include <array>
#include <vector>

#include "gait/aps.h"
#include "gait/legs.h"

namespace pronk::gait {

// [start, end) as fractions of the leg's cycle (D_f for the fore legs, D_h for the hind
// legs, both counted from LF's touch-down at t = 0, as schedule_at() does).
struct Interval {
  double start = 0.0;
  double end = 0.0;
  bool operator==(const Interval&) const = default;
};

// One stance bar per leg, split in two where it wraps past the end of the cycle, so every
// interval lies in [0, 1]; ordered by start.
std::array<std::vector<Interval>, kNumLegs> stance_intervals(const ApsParams& aps);

// A stretch of time during which the same legs are in planned stance.
struct StanceSegment {
  double start_s = 0.0;
  double end_s = 0.0;
  unsigned mask = 0;   // bit i set: leg i in stance
  int count = 0;       // legs in stance
};

// The planned stance over [t0, t1) as consecutive segments (events closer than 1e-9 of a
// cycle are merged, so rounding does not produce slivers).
std::vector<StanceSegment> stance_profile(const ApsParams& aps, double t0, double t1);

struct GaitFigures {
  double flight_fraction = 0.0;          // fraction of time with no leg in planned stance
  double flight_phases_per_cycle = 0.0;  // separate flight phases per fore cycle
  int min_legs_in_stance = 0;
  int max_legs_in_stance = 0;
  double window_s = 0.0;                 // the time the figures were taken over
};

// In steady state the figures are exact over one cycle. With D_h != D_f the pattern does
// not repeat every cycle, and they are averages over 100 fore cycles from t = 0.
GaitFigures gait_figures(const ApsParams& aps);

}  // namespace pronk::gait
