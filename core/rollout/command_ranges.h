#pragma once
// The ranges that the command profile, gait changes and gait families share: one number
// each, so that a schedule's knot, a family member's speed and a profile's end speed are
// held to the same bounds, and the blends of a change and of a family to the same length.
namespace pronk::rollout {

inline constexpr double kMaxForwardSpeedMps = 3.0;     // |forward speed| commanded
inline constexpr double kMaxTransitionStrides = 100.0;  // strides a gait transition blends over

}  // namespace pronk::rollout
