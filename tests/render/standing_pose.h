#pragma once
// The standing robot the render tests draw: feet under the hips, hips 0.42 m above the
// ground (starleth.md's default torso height), joint angles from the model's IK.
#include <Eigen/Geometry>

#include "model/robot_model.h"

namespace pronk::render::testing {

struct StandingPose {
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  model::JointVector q = model::JointVector::Zero();
};

inline StandingPose standing_pose(const model::RobotModel& robot, double hip_height_m = 0.42) {
  StandingPose p;
  p.base_pose.translation() = Eigen::Vector3d(0, 0, hip_height_m);
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const model::Vec3 foot = robot.leg(leg).hip + model::Vec3(0, 0, -(hip_height_m - robot.leg(leg).foot_radius_m));
    p.q.segment<3>(3 * leg) = robot.inverse_kinematics(leg, foot);
  }
  return p;
}

}  // namespace pronk::render::testing
