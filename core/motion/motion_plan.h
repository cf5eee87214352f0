#pragma once
// What goes into and comes out of the motion generator each control tick. World frame
// throughout: z up, gravity -z; "heading" is the yaw of the body's x axis.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "gait/legs.h"
#include "gait/schedule.h"

namespace pronk::motion {

using Vec3 = Eigen::Vector3d;

// The measured (or estimated) state the controller has at this tick.
struct MeasuredState {
  Vec3 base_position = Vec3::Zero();
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();   // base to world
  Vec3 base_linear_velocity = Vec3::Zero();
  Vec3 base_angular_velocity = Vec3::Zero();
  std::array<Vec3, gait::kNumLegs> foot_position{};   // foot centres
  std::array<bool, gait::kNumLegs> foot_contact{};     // measured ground contact
};

// The desired motion, in the heading frame.
struct Command {
  double forward_mps = 0.0;
  double lateral_mps = 0.0;    // positive to the left
  double yaw_rate_radps = 0.0; // positive counter-clockwise seen from above
};

struct LegPlan {
  gait::LegState state = gait::LegState::Stance;   // planned
  double phase = 0.0;                  // planned stance or swing phase, [0, 1)
  gait::LegSchedule schedule;          // also: next touch-down / lift-off, durations
  Vec3 foot_position = Vec3::Zero();   // desired foot centre [m]
  Vec3 foot_velocity = Vec3::Zero();   // [m/s]; zero in stance
  Vec3 liftoff_position = Vec3::Zero();   // where the current (or last) swing began
  Vec3 touchdown_target = Vec3::Zero();   // foot placement target (in stance: the foothold)
  double com_weight = 1.0;             // this foot's weight in the CoM target
  bool reach_limited = false;          // the target was pulled back into the leg's reach
};

struct BodyPlan {
  Vec3 position = Vec3::Zero();        // base origin [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Vec3 linear_velocity = Vec3::Zero(); // [m/s]
  Vec3 angular_velocity = Vec3::Zero();   // [rad/s]
  double heading_rad = 0.0;            // desired yaw (integrated yaw-rate command)
  double pitch_rad = 0.0;              // from the hip height curves
  double hip_height_fore_m = 0.0;      // over the estimated ground
  double hip_height_hind_m = 0.0;
  double ground_z = 0.0;               // estimated ground height under the robot [m]
};

struct MotionPlan {
  double time_s = 0.0;                 // on the gait clock, 0 = LF's first touch-down
  gait::GaitState gait;
  std::array<LegPlan, gait::kNumLegs> legs{};
  BodyPlan body;
};

}  // namespace pronk::motion
