#pragma once
// Leg control (Gehring et al. 2013): support legs are torque controlled to apply the
// force distribution's ground reaction force, tau = -J^T F plus the leg's own gravity
// compensation; the other legs follow a foot target through inverse kinematics and the
// actuator's joint PD (position mode).
#include <string_view>

#include "control/force_distribution.h"
#include "control/joint_command.h"
#include "model/robot_model.h"
#include "param/scalar.h"

namespace pronk::control {

struct LegControlParams : param::Visitable<LegControlParams> {
  // Position-mode PD of ETH's rigid-joint simulation (starleth.md).
  double kp_haa = 70.0, kd_haa = 3.1;
  double kp_hfe = 70.0, kd_hfe = 3.2;
  double kp_kfe = 26.0, kd_kfe = 0.2;
  // The force distribution's torque limits for support legs (starleth.md): HAA and HFE to
  // +-20 Nm; the knee to 20 Nm in the supporting direction only (its series-elastic
  // spring is unilateral), when knee_unilateral is 1. At most the controller clamp of
  // 20 Nm (actuate/actuator.h clamps every command there anyway): a lower value keeps a
  // margin.
  double stance_torque_limit_nm = 20.0;
  double knee_unilateral = 1.0;
  bool operator==(const LegControlParams&) const = default;

  Eigen::Vector3d kp() const { return {kp_haa, kp_hfe, kp_kfe}; }
  Eigen::Vector3d kd() const { return {kd_haa, kd_hfe, kd_kfe}; }

  // What visit() walks (param::Visitable).
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    const param::Range kp{0.0, param::kInf, false, false, 10.0, 300.0};
    const param::Range kd{0.0, param::kInf, false, false, 0.0, 10.0};
    f(std::string_view("kp_haa"), s.kp_haa, kp);
    f(std::string_view("kd_haa"), s.kd_haa, kd);
    f(std::string_view("kp_hfe"), s.kp_hfe, kp);
    f(std::string_view("kd_hfe"), s.kd_hfe, kd);
    f(std::string_view("kp_kfe"), s.kp_kfe, kp);
    f(std::string_view("kd_kfe"), s.kd_kfe, kd);
    f(std::string_view("stance_torque_limit_nm"), s.stance_torque_limit_nm,
      param::with_typical(param::open_closed(0.0, 20.0), 10.0, 20.0));
    f(std::string_view("knee_unilateral"), s.knee_unilateral, param::closed(0.0, 1.0));
  }
};

// The support leg's torque limits for the force distribution, in the QP's convention
// (tau = -J^T F + tau_offset, see force_distribution.h), with J world-aligned.
TorqueLimits support_torque_limits(const model::RobotModel& model, int leg, const LegControlParams& params,
                                   const Eigen::Matrix3d& jacobian_world, const Eigen::Vector3d& gravity_torque);

// Fills leg `leg` of `command` for a support leg applying ground reaction `force_world`;
// J is the leg's foot Jacobian at q (RobotModel::foot_jacobian, base frame).
void command_support_leg(int leg, const model::LegJoints& q, const Eigen::Matrix3d& J,
                         const Eigen::Matrix3d& base_rotation, const Eigen::Vector3d& force_world,
                         const Eigen::Vector3d& gravity_torque, JointCommand& command);

// Fills leg `leg` of `command` for a position-controlled leg whose foot should be at
// `foot_base` moving with `foot_velocity_base` (both relative to the base, base frame).
// Returns false if the target was out of reach (it is then projected onto the reach).
bool command_position_leg(const model::RobotModel& model, int leg, const model::LegJoints& q,
                          const Eigen::Vector3d& foot_base, const Eigen::Vector3d& foot_velocity_base,
                          const Eigen::Vector3d& gravity_torque, const LegControlParams& params,
                          JointCommand& command);

}  // namespace pronk::control
