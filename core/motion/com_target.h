#pragma once
// The CoM target of ETH's 2013 controller: a time-varying weighted mean of the feet, so
// the body shifts towards the legs that support it and away from a leg about to lift off
// (starleth.md: w_min, phi_st0, phi_sw0).
#include <Eigen/Core>
#include <array>

#include "gait/legs.h"
#include "motion/motion_params.h"

namespace pronk::motion {

// In stance: 1 until stance phase phi_st0, then linearly down to w_min at lift-off.
// In swing: w_min until swing phase phi_sw0, then linearly up to 1 at touch-down.
// Continuous over lift-off and touch-down.
double com_weight(gait::LegState state, double phase, const MotionParams& p);

// The weighted mean of the feet's horizontal positions (weights > 0).
Eigen::Vector2d com_target(const std::array<Eigen::Vector3d, gait::kNumLegs>& feet,
                           const std::array<double, gait::kNumLegs>& weights);

}  // namespace pronk::motion
