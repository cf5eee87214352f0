#include "render_source.h"

namespace pronk::app {

StandingSource::StandingSource(const model::RobotModel& robot, const gait::ApsParams& aps)
    : robot_(robot), world_(robot), clock_(aps) {
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const model::LegInfo& L = robot.leg(leg);
    q_stand_.segment<3>(3 * leg) =
        robot.inverse_kinematics(leg, L.hip + model::Vec3(0, 0, -(kHipHeightM - L.foot_radius_m)));
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = model::Vec3(0, 0, kDropHeightM);
  world_.reset(pose, q_stand_);
}

model::JointVector StandingSource::control_torques() const {
  // starleth.md: the rigid-joint PD gains of ETH's simulation.
  constexpr double kp[3] = {70, 70, 26}, kd[3] = {3.1, 3.2, 0.2};
  const sim::RobotState& s = world_.state();
  const model::Mat3 R = s.base_pose.linear();
  const model::Vec3 gravity_in_base = R.transpose() * world_.settings().gravity;
  // Each foot carries a quarter of the weight: the joints supply -J^T f for the ground's
  // push f on the foot, so the PD only corrects, instead of sagging under the load.
  const model::Vec3 support = -gravity_in_base * robot_.total_mass() / model::kNumLegs;
  model::JointVector tau;
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const model::LegJoints q = s.q.segment<3>(3 * leg);
    model::LegJoints ff = robot_.gravity_torques(leg, q, gravity_in_base);
    if (s.feet[leg].contact) ff -= robot_.foot_jacobian(leg, q).transpose() * support;
    for (int k = 0; k < 3; ++k) {
      const int j = 3 * leg + k;
      tau[j] = kp[k] * (q_stand_[j] - s.q[j]) - kd[k] * s.dq[j] + ff[k];
    }
  }
  return tau;
}

SourceFrame StandingSource::advance_to(double time_s) {
  const double dt = world_.settings().time_step_s;
  while (world_.time() + 0.5 * dt < time_s) {
    world_.set_joint_torques(control_torques());
    world_.step();
    clock_.advance(dt);
  }
  return {&world_.state(), clock_.state(), false, clock_.params(), clock_.params()};
}

RolloutSource::RolloutSource(const model::RobotModel& robot, const preset::Preset& preset)
    : sim_(robot, preset.setup()) {}

SourceFrame RolloutSource::advance_to(double time_s) {
  const double dt = sim_.setup().simulation.time_step_s;
  while (sim_.time_s() + 0.5 * dt < time_s) sim_.step();
  const gait::GaitClock& clock = sim_.controller().motion_generator().clock();
  return {&sim_.state(), clock.state(), sim_.fall().fell, clock.params(), sim_.setup().gait};
}

std::string RolloutSource::description() const {
  return "closed-loop roll-out, gait starts at " + std::to_string(sim_.setup().simulation.settle_s).substr(0, 4) + " s";
}

std::unique_ptr<StateSource> make_state_source(const model::RobotModel& robot, const preset::Preset& preset,
                                               bool standing) {
  if (standing) return std::make_unique<StandingSource>(robot, preset.gait);
  return std::make_unique<RolloutSource>(robot, preset);
}

}  // namespace pronk::app
