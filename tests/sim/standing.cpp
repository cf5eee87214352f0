#include "standing.h"

namespace pronk::sim::test_support {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

JointVector standing_pose(const model::RobotModel& m, double hip_height) {
  JointVector q;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto& L = m.leg(leg);
    const Vec3 foot = L.hip + Vec3(0, 0, -(hip_height - L.foot_radius_m));
    q.segment<3>(3 * leg) = m.inverse_kinematics(leg, foot);
  }
  return q;
}

JointVector joint_pd(const RobotState& s, const JointVector& q_des) {
  const double kp[3] = {70, 70, 26}, kd[3] = {3.1, 3.2, 0.2};
  JointVector tau;
  for (int j = 0; j < kNumJoints; ++j) tau[j] = kp[j % 3] * (q_des[j] - s.q[j]) - kd[j % 3] * s.dq[j];
  return tau;
}

void drop_and_hold(World& world, double drop_height, double seconds, const JointVector& q_des) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vec3(0, 0, drop_height);
  world.reset(pose, q_des);
  const int steps = static_cast<int>(seconds / world.settings().time_step_s + 0.5);
  for (int i = 0; i < steps; ++i) {
    world.set_joint_torques(joint_pd(world.state(), q_des));
    world.step();
  }
}

}  // namespace pronk::sim::test_support
