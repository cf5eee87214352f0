#include "actuate/actuator.h"

#include <algorithm>
#include <cmath>

namespace pronk::actuate {

ActuatorLimits ActuatorLimits::of(const model::RobotModel& model) {
  ActuatorLimits l;
  l.controller_clamp_nm = model.figures().controller_clamp_nm;
  l.power_limit_w = model.figures().power_limit_w;
  for (int j = 0; j < kNumJoints; ++j) {
    l.hardware_torque_nm[j] = model.joint(j).effort_nm;
    l.speed_limit_radps[j] = model.joint(j).velocity_radps;
  }
  return l;
}

double speed_limited_torque(double tau, double dq, double max_torque, double speed_limit) {
  tau = std::clamp(tau, -max_torque, max_torque);
  if (tau * dq <= 0.0) return tau;   // braking or still: always available
  const double taper_from = 0.9 * speed_limit;
  const double speed = std::abs(dq);
  if (speed <= taper_from) return tau;
  const double scale = std::clamp((speed_limit - speed) / (speed_limit - taper_from), 0.0, 1.0);
  return std::clamp(tau, -max_torque * scale, max_torque * scale);
}

ActuatorModel::ActuatorModel(const ActuatorLimits& limits, const ActuatorParams& params, double time_step_s)
    : limits_(limits), params_(params), dt_(time_step_s) {
  set_params(params);
}

void ActuatorModel::set_params(const ActuatorParams& params) {
  params_ = params;
  const auto steps = static_cast<std::size_t>(std::lround(params.delay_s / dt_));
  if (steps + 1 != delay_line_.size()) {
    delay_line_.assign(steps + 1, control::JointCommand{});
    head_ = 0;
    primed_ = false;
  }
}

void ActuatorModel::reset() {
  std::fill(delay_line_.begin(), delay_line_.end(), control::JointCommand{});
  head_ = 0;
  primed_ = false;
  lagged_.setZero();
  state_ = {};
}

const JointVector& ActuatorModel::step(const control::JointCommand& command, const JointVector& q,
                                       const JointVector& dq) {
  // Until the line has filled, the drive acts on the first command it got (the robot
  // starts holding its pose, not limp).
  if (!primed_) {
    std::fill(delay_line_.begin(), delay_line_.end(), command);
    primed_ = true;
  }
  delay_line_[head_] = command;
  head_ = (head_ + 1) % delay_line_.size();
  const control::JointCommand& acting = delay_line_[head_];   // the oldest: delay_s ago

  state_.desired = control::actuator_torque(acting, q, dq);
  // First order lag, exact for a constant input over the step.
  const double alpha = params_.torque_bandwidth_hz > 0 ? 1.0 - std::exp(-2.0 * M_PI * params_.torque_bandwidth_hz * dt_)
                                                       : 1.0;
  for (int j = 0; j < kNumJoints; ++j) {
    const double clamped = std::clamp(state_.desired[j], -limits_.controller_clamp_nm, limits_.controller_clamp_nm);
    state_.controller_clamped[j] = clamped != state_.desired[j];
    lagged_[j] += alpha * (clamped - lagged_[j]);
    const double applied =
        speed_limited_torque(lagged_[j], dq[j], limits_.hardware_torque_nm[j], limits_.speed_limit_radps[j]);
    state_.hardware_limited[j] = applied != lagged_[j];
    state_.applied[j] = applied;
  }
  return state_.applied;
}

}  // namespace pronk::actuate
