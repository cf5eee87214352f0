#pragma once
// What the robot knows of itself, as the real StarlETH does: an IMU on the trunk (noise,
// drifting biases), joint encoders with noise and contact flags, fused by the state
// estimator (estimate/) into the base pose and twist the controller reads. The true
// state stays with the simulation, for metrics and plots only.
//
// Sensor (sensor.h) then adds its optional white noise on top of the estimate: the
// "robot-like noise" scenarios and the curriculum's noise stages.
#include <cstdint>

#include "control/controller.h"
#include "estimate/estimator_params.h"
#include "estimate/imu_model.h"
#include "estimate/state_estimator.h"
#include "random/random.h"
#include "rollout/sensor.h"
#include "sim/world.h"

namespace pronk::rollout {

class OnboardSensing {
 public:
  // use_estimator false: the controller reads the true base state (plus Sensor's noise),
  // for comparing against ideal sensing.
  OnboardSensing(const model::RobotModel& model, const SensorNoise& noise, const estimate::EstimatorParams& params,
                 std::uint64_t seed, bool use_estimator);

  // The robot is placed: the estimator starts from the true pose, at rest.
  void reset(const sim::RobotState& s);
  // A reading `dt` after the previous one (the acceleration the IMU feels is taken over dt).
  control::Measurement measure(const sim::RobotState& s, double dt);

  void set_noise(const SensorNoise& noise) { sensor_.set_noise(noise); }
  // Feet the estimator's slip gate re-anchored since the reset (0 with ideal sensing).
  int estimator_slips() const { return use_estimator_ ? estimator_.slips() : 0; }

 private:
  estimate::EstimatorParams params_;
  std::uint64_t seed_;
  bool use_estimator_;
  estimate::ImuModel imu_;
  estimate::StateEstimator estimator_;
  random::Random encoder_rng_;
  Sensor sensor_;
  Eigen::Vector3d last_velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace pronk::rollout
