#pragma once
// Test helper: StarlETH's standing pose and a joint PD that holds it.
#include "sim/world.h"

namespace pronk::sim::test_support {

// The shipped StarlETH model, loaded once.
const model::RobotModel& starleth();

// Joint angles with every foot straight below its hip, hips `hip_height` above ground.
JointVector standing_pose(const model::RobotModel& m, double hip_height);
// The rigid-joint PD of ETH's simulation (starleth.md): HAA 70/3.1, HFE 70/3.2, KFE 26/0.2.
JointVector joint_pd(const RobotState& s, const JointVector& q_des);
// Drops the robot with its base `drop_height` up and holds the pose with joint PD for `seconds`.
void drop_and_hold(World& world, double drop_height, double seconds, const JointVector& q_des);

}  // namespace pronk::sim::test_support
