#include "control/leg_control.h"

#include <algorithm>
#include <cmath>

namespace pronk::control {

TorqueLimits support_torque_limits(const model::RobotModel& model, int leg, const LegControlParams& params,
                                   const Eigen::Matrix3d& jacobian_world, const Eigen::Vector3d& gravity_torque) {
  TorqueLimits t;
  t.jacobian = jacobian_world;
  t.tau_offset = gravity_torque;
  const double lim = params.stance_torque_limit_nm;
  t.tau_min = Eigen::Vector3d::Constant(-lim);
  t.tau_max = Eigen::Vector3d::Constant(lim);
  if (params.knee_unilateral >= 0.5) {
    // Body weight bends a knee further along its knee_sign; the supporting torque opposes it.
    if (model.leg(leg).knee_sign < 0)
      t.tau_min[2] = 0.0;
    else
      t.tau_max[2] = 0.0;
  }
  return t;
}

void command_support_leg(int leg, const model::LegJoints& q, const Eigen::Matrix3d& J,
                         const Eigen::Matrix3d& base_rotation, const Eigen::Vector3d& force_world,
                         const Eigen::Vector3d& gravity_torque, JointCommand& c) {
  // The ground pushes the foot with F; holding it statically takes tau = -J^T F.
  const Eigen::Vector3d tau = -J.transpose() * (base_rotation.transpose() * force_world) + gravity_torque;
  c.tau_ff.segment<3>(3 * leg) = tau;
  c.kp.segment<3>(3 * leg).setZero();
  c.kd.segment<3>(3 * leg).setZero();
  c.q_des.segment<3>(3 * leg) = q;
  c.dq_des.segment<3>(3 * leg).setZero();
}

bool command_position_leg(const model::RobotModel& model, int leg, const model::LegJoints& q,
                          const Eigen::Vector3d& foot_base, const Eigen::Vector3d& foot_velocity_base,
                          const Eigen::Vector3d& gravity_torque, const LegControlParams& params, JointCommand& c) {
  bool reachable = true;
  model::LegJoints q_des = model.inverse_kinematics(leg, foot_base, &reachable);
  // Keep the target inside the joint range: the limits are mechanical stops.
  for (int k = 0; k < 3; ++k) {
    const auto& j = model.leg(leg).joints[k];
    q_des[k] = std::clamp(q_des[k], j.lower_rad, j.upper_rad);
  }
  const Eigen::Matrix3d J = model.foot_jacobian(leg, q_des);
  Eigen::Vector3d dq_des = Eigen::Vector3d::Zero();
  // Near a singular (stretched) leg the joint speeds for a foot velocity are unbounded;
  // then the PD tracks the position alone.
  if (std::abs(J.determinant()) > 1e-5) dq_des = J.partialPivLu().solve(foot_velocity_base);
  if (!dq_des.allFinite()) dq_des.setZero();
  c.q_des.segment<3>(3 * leg) = q_des;
  c.dq_des.segment<3>(3 * leg) = dq_des;
  c.kp.segment<3>(3 * leg) = params.kp();
  c.kd.segment<3>(3 * leg) = params.kd();
  c.tau_ff.segment<3>(3 * leg) = gravity_torque;
  return reachable;
}

}  // namespace pronk::control
