#pragma once
// The base's attitude as the roll-out reports and judges it: Z-Y-X angles of a rotation
// (heading about world z, then pitch, positive nose down, then roll). Shared by the fall
// rules, the metrics, the trace and the pushes' heading frame.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace pronk::rollout {

inline double heading_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }
inline double pitch_of(const Eigen::Matrix3d& R) { return std::asin(std::clamp(-R(2, 0), -1.0, 1.0)); }
inline double roll_of(const Eigen::Matrix3d& R) { return std::atan2(R(2, 1), R(2, 2)); }

}  // namespace pronk::rollout
