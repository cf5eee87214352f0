#include "motion/foot_placement.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace pronk::motion {

namespace {
Eigen::Matrix2d yaw_rotation(double yaw) { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }
}  // namespace

Placement place_foot(const PlacementInput& in, const MotionParams& p) {
  Placement out;
  const Eigen::Matrix2d r = yaw_rotation(in.heading_rad);
  // Pendulum length: hip over the plane of the foot centres, kept positive for a robot
  // that has fallen or not yet risen.
  const double h = std::max(0.05, in.hip.z() - in.ground_z);
  out.feedback_step = p.placement_feedback_gain * std::sqrt(h / kGravity) * (r.transpose() * (in.velocity - in.desired_velocity));
  // Only when on: adding even a zero term would move every gait in the last bits.
  if (p.placement_integral_gain > 0.0)
    out.feedback_step += p.placement_integral_gain * std::sqrt(h / kGravity) *
                         Eigen::Vector2d(in.speed_error_integral.x(), p.placement_integral_lateral_share * in.speed_error_integral.y());
  out.feedforward_step = p.placement_feedforward_gain * 0.5 * in.stance_duration_s * (r.transpose() * in.desired_hip_velocity);
  Eigen::Vector2d step = out.feedback_step + out.feedforward_step;
  for (int k = 0; k < 2; ++k) {
    const double clamped = std::clamp(step[k], -p.placement_step_limit_m, p.placement_step_limit_m);
    out.step_limited |= clamped != step[k];
    step[k] = clamped;
  }
  Eigen::Vector2d xy = in.hip.head<2>() + r * (in.offset + step);

  // Keep the foot centre within max_reach - margin of the HFE joint: on the ground plane
  // that is a disc around the point below the joint.
  const double reach = std::max(0.0, in.max_reach_m - p.placement_reach_margin_m);
  const double dz = in.reach_centre.z() - in.ground_z;
  const double radius_sq = reach * reach - dz * dz;
  const Eigen::Vector2d centre = in.reach_centre.head<2>();
  const Eigen::Vector2d d = xy - centre;
  if (radius_sq <= 0.0) {
    // Out of reach even straight down (body too high): as close as it gets.
    out.reach_limited = d.squaredNorm() > 0.0;
    xy = centre;
  } else if (d.squaredNorm() > radius_sq) {
    out.reach_limited = true;
    xy = centre + d * (std::sqrt(radius_sq) / d.norm());
  }
  out.target = {xy.x(), xy.y(), in.ground_z};
  return out;
}

}  // namespace pronk::motion
