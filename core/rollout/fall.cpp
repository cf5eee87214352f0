#include "rollout/fall.h"

#include <cmath>
#include <cstdio>

#include "rollout/attitude.h"

namespace pronk::rollout {

namespace {
std::string metres(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace

FallCheck check_fall(const sim::RobotState& s, double fall_height_m) {
  const double kMaxTilt = 60.0 * M_PI / 180.0;
  if (!s.base_pose.matrix().allFinite() || !s.q.allFinite() || !s.dq.allFinite() ||
      !s.base_linear_velocity.allFinite())
    return {true, "the simulation diverged (non-finite state)"};
  if (s.base_linear_velocity.norm() > 50.0 || s.base_angular_velocity.norm() > 100.0 ||
      s.dq.cwiseAbs().maxCoeff() > 200.0)
    return {true, "the simulation diverged (exploding velocities)"};
  if (s.base_pose.translation().z() < fall_height_m)
    return {true, "the base went below " + metres(fall_height_m) + " m"};
  if (s.base_contact) return {true, "the trunk touched the ground"};
  for (int leg = 0; leg < 4; ++leg)
    if (s.knee_contact[leg]) return {true, std::string("the ") + model::kLegNames[leg] + " knee touched the ground"};
  // Roll and pitch from the body's z axis: tilt about the world-aligned heading axes.
  const Eigen::Matrix3d R = s.base_pose.linear();
  const double pitch = pitch_of(R);
  const double roll = roll_of(R);
  if (std::abs(roll) > kMaxTilt) return {true, "roll exceeded 60 degrees"};
  if (std::abs(pitch) > kMaxTilt) return {true, "pitch exceeded 60 degrees"};
  return {};
}

}  // namespace pronk::rollout
