#pragma once
// Inverted-pendulum foot placement (Raibert's rule as in ETH's 2013 controller, see
// starleth.md): the swing foot's target is below the hip, moved by a default offset, a
// feed-forward step v_des T_stance / 2 (the neutral point: the hip passes over the foot at
// mid stance) and a feedback step k_fb (v_ref - v_des) sqrt(h / g) that steps further the
// faster the robot is than commanded, which brakes it, with an optional integral part
// k_i sqrt(h / g) * integral (v - v_des) dt for a steady offset. The steps are clamped fore-aft and
// laterally, and the target is kept inside the leg's reach.
#include <Eigen/Core>

#include "motion/motion_params.h"

namespace pronk::motion {

inline constexpr double kGravity = 9.81;
// The largest speed bias the integral feedback can learn, k_i * integral [m/s].
inline constexpr double kPlacementIntegralLimit = 0.5;

struct PlacementInput {
  Eigen::Vector3d hip;             // HAA joint, world [m]
  Eigen::Vector3d reach_centre;    // HFE joint, world [m]
  double max_reach_m = 0.0;        // from the reach centre to the foot centre
  Eigen::Vector2d velocity;        // measured v_ref = (v_hip + v_base) / 2, world xy [m/s]
  Eigen::Vector2d desired_velocity;      // v_des at the same point, world xy [m/s]
  Eigen::Vector2d desired_hip_velocity;  // v_des of the hip, world xy, for the feed-forward
  Eigen::Vector2d speed_error_integral = Eigen::Vector2d::Zero();  // of (v - v_des) dt, heading frame [m]
  double heading_rad = 0.0;        // yaw of the frame the offsets and limits are in
  double ground_z = 0.0;           // foot centre height when the foot is on the ground
  double stance_duration_s = 0.0;  // of the coming stance, DF D
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();   // this leg's default offset, heading frame
};

struct Placement {
  Eigen::Vector3d target;           // foot centre, world [m]
  Eigen::Vector2d feedback_step;    // heading frame, before clamping [m]
  Eigen::Vector2d feedforward_step; // heading frame, before clamping [m]
  bool step_limited = false;        // a step component hit placement_step_limit_m
  bool reach_limited = false;       // the target was pulled back into the reach
};

Placement place_foot(const PlacementInput& in, const MotionParams& p);

}  // namespace pronk::motion
