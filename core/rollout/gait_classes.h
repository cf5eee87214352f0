#pragma once
// Which gaits a roll-out ran, read from its measured footfalls alone (no plan): every
// stride (one interval between two LF touch-downs) gives the APS numbers it measured -
// cycle, duty factors, fore, pair and hind lags - and the share of time with no foot on
// the ground, and gait::classify() names it. A roll-out that changes gait (--then, an
// automatic gait) passes through several classes; `gait_classes_seen` lists them in order.
#include <array>
#include <string>
#include <vector>

#include "gait/classify.h"
#include "rollout/metrics.h"

namespace pronk::rollout {

// Measured lags wander more than optimized ones sit off their values: a trot's hind pair
// lands 0.05 cycle late in MuJoCo. Flight under 3 % of a stride is a foot's late
// touch-down rather than a flight phase.
inline constexpr double kMeasuredLagTolerance = 0.1;   // cycles
inline constexpr double kMinMeasuredFlight = gait::kMinFlyingTrotFlight;   // share of a stride
// No gait of a robot this size cycles faster: LF touch-downs closer than this are one.
inline constexpr double kMinStrideS = 0.15;

struct MeasuredStride {
  double start_s = 0.0;          // LF touch-down opening it (gait time)
  gait::ApsParams aps;           // as measured (D_h == D_f == the stride's length)
  double flight_fraction = 0.0;  // share of the stride with no foot in contact
  bool complete = false;         // every leg touched down in it
  gait::GaitClass gait_class = gait::GaitClass::Other;
};

// Every whole stride in [from_s, to_s].
std::vector<MeasuredStride> measured_strides(const std::array<LegFootfalls, 4>& legs, double from_s, double to_s);

// The class of a measured stride: classify() with kMeasuredLagTolerance, the trot split
// into trot and flying trot by the flight measured rather than planned.
gait::GaitClass classify_measured(const gait::ApsParams& aps, double flight_fraction, bool complete);

// The classes (gait::class_name) in the order the roll-out ran them: a class counts once
// it holds for `min_strides` strides in a row, or for `min_seconds` (a slow walk's single
// stride before a change is a walk), and is listed again only after another. A blend's
// stride reads "other", so "other" needs the strides.
std::vector<std::string> gait_classes_seen(const RolloutMetrics& metrics, int min_strides = 2, double min_seconds = 2.0);

}  // namespace pronk::rollout
