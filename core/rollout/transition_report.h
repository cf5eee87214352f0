#pragma once
// How a gait transition went, from the measured touch-downs of a roll-out: the fore, pair
// and hind lags of every stride after the change against the new diagram, and the stride
// from which they stay on it. A stride is one interval between two measured LF
// touch-downs; its lags are the touch-downs of RF, LH (both against LF) and RH (against
// LH, in LH's own interval) nearest to where the diagram puts them.
#include <array>
#include <string>
#include <vector>

#include "rollout/metrics.h"
#include "rollout/setup.h"

namespace pronk::rollout {

inline constexpr double kLagTolerance = 0.05;   // cycles: "on the diagram"

struct StrideLags {
  double start_s = 0.0;              // LF touch-down opening the stride (gait time)
  std::array<double, 3> lags{};      // FL, PL, HL measured; NaN where a leg did not step
  double worst_error = 0.0;          // largest |measured - planned| of the three (cycles); inf if one is missing
};

struct TransitionReport {
  std::string to;                    // GaitChange::name
  double at_s = 0.0;
  double strides = 0.0;              // of blending asked for
  gait::Rephase rephase = gait::Rephase::LeastMovement;
  std::array<double, 3> planned{};   // the new diagram's FL, PL, HL
  std::vector<StrideLags> strides_after;   // every stride starting after at_s, up to the next change
  // 1-based index of the first stride from which every later one is within kLagTolerance;
  // -1 if the lags never settled (or no stride was measured).
  int settled_stride = -1;
};

// The measured lags of every stride lying in [from_s, to_s] against `planned`.
std::vector<StrideLags> stride_lags(const std::array<LegFootfalls, 4>& legs, const gait::ApsParams& planned,
                                    double from_s, double to_s);

// One report per change of `setup`, from the roll-out's footfalls.
std::vector<TransitionReport> transition_reports(const Setup& setup, const RolloutMetrics& metrics);

}  // namespace pronk::rollout
