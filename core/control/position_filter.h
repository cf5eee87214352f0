#pragma once
// A complementary filter on the measured base position, for the controller (off unless
// `control.base_position_filter_s` > 0). The position is predicted with the measured
// velocity and pulled towards the measured position with time constant tau: the white
// jitter of a position estimate (1 cm at 400 Hz in the stress suite's sensor model)
// would otherwise reach the swing feet's targets, which the controller converts to the
// body frame with that position, and whip the light shanks at 13-15 rad/s
// (docs/results.md, session 15). A steady drift of the estimate passes through after a
// few tau; a velocity error biases the filtered position by at most tau times that error.
#include <Eigen/Core>

namespace pronk::control {

class PositionFilter {
 public:
  // The next tick starts over from its measurement.
  void reset() { started_ = false; }

  // One tick with time constant tau_s (the controller's parameter, so a live change acts
  // at once); tau_s <= 0 is no filtering: the measured position, and the next tick with a
  // time constant starts over from its measurement.
  const Eigen::Vector3d& update(const Eigen::Vector3d& measured, const Eigen::Vector3d& velocity, double dt,
                                double tau_s) {
    if (!(tau_s > 0.0) || !started_) {
      position_ = measured;
      started_ = tau_s > 0.0;
      return position_;
    }
    const Eigen::Vector3d predicted = position_ + dt * velocity;
    position_ = predicted + (dt / (tau_s + dt)) * (measured - predicted);
    return position_;
  }

 private:
  bool started_ = false;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
};

}  // namespace pronk::control
