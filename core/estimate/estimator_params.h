#pragma once
// EstimatorParams: the noise figures of the robot's proprioceptive sensors, used twice.
// The IMU model draws its readings with them, and the state estimator uses the same
// numbers as its process and measurement noise, so that by default the filter models the
// sensors it is given (a consistent filter). A study of a mis-tuned filter passes two
// different structs.
//
// Units: white-noise figures are densities (unit / sqrt(Hz)); sampled at a step dt, one
// sample's standard deviation is density / sqrt(dt). Random walks are densities of the
// walk's rate (unit / s / sqrt(Hz)); over a step dt the walk moves by density * sqrt(dt).
//
// Defaults: an ADIS16448-class MEMS IMU (the class on ETH's legged robots and in the EuRoC
// data set) and absolute joint encoders, rounded up a little for a walking robot's
// vibration.
#include <string_view>

#include "param/scalar.h"

namespace pronk::estimate {

struct EstimatorParams : param::Visitable<EstimatorParams> {
  // Gyro rate noise. ADIS16448 datasheet: 0.0135 deg/s/sqrt(Hz) = 2.4e-4 rad/s/sqrt(Hz)
  // (angular random walk 0.66 deg/sqrt(h)). A consumer-grade gyro is ~10x to 40x worse.
  double gyro_noise_radps_sqrthz = 2.4e-4;
  // Gyro bias random walk. EuRoC's calibration of the ADIS16448 gives 1.9e-5
  // rad/s^2/sqrt(Hz): after 10 s the bias has moved ~6e-5 rad/s, the datasheet's bias
  // instability (14.5 deg/h = 7e-5 rad/s), so "slowly drifting" means over tens of seconds.
  double gyro_bias_walk_radps2_sqrthz = 2.0e-5;
  // Turn-on gyro bias (standard deviation per axis), and the filter's prior on it. 0.3
  // deg/s is a MEMS gyro after a factory calibration but before any in-run estimate.
  double gyro_bias_initial_radps = 0.005;
  // Accelerometer noise. ADIS16448: 0.23 mg/sqrt(Hz) = 2.3e-3 m/s^2/sqrt(Hz).
  double accel_noise_mps2_sqrthz = 2.3e-3;
  // Accelerometer bias random walk: chosen so that over 10 s it reaches about the
  // datasheet's bias instability (0.25 mg = 2.5e-3 m/s^2): 1e-3 m/s^3/sqrt(Hz).
  double accel_bias_walk_mps3_sqrthz = 1.0e-3;
  // Turn-on accelerometer bias (per axis) and the filter's prior: 5 mg.
  double accel_bias_initial_mps2 = 0.05;
  // Joint encoder angle noise: a 12-bit absolute encoder on the joint output has 1.5 mrad
  // steps (0.45 mrad rms quantization); 1 mrad leaves room for eccentricity. It enters
  // the kinematic measurement's covariance through the leg Jacobian, J R_q J^T.
  double joint_angle_noise_rad = 0.001;
  // Joint speed noise (a filtered encoder difference). Not used by the filter, which
  // measures foot positions only (Bloesch 2012); it describes the dq reading the caller
  // gives the controller, and the same encoder would give the velocity measurement of a
  // later filter.
  double joint_speed_noise_radps = 0.05;
  // Kinematic model error of the foot position in the base frame (link lengths, the
  // foot's rolling on its 2.5 cm sphere is not in it: that is foot motion, below).
  double foot_position_noise_m = 0.002;
  // Foothold process noise while a foot counts as in contact (Bloesch 2012: the foothold
  // is a state with a random walk): the foot centre rolling on its 2.5 cm sphere and
  // small slips. It trades anchoring against slip tolerance; measured (tests/estimate):
  // 0.01 -> 0.003 -> 0.001 m/sqrt(s) gives 5.4 -> 2.7 -> 1.9 mm/s velocity error standing
  // in the Bullet world but 8.9 -> 11 -> 13 mm/s with the body swaying on sliding feet.
  double foot_contact_noise_m_sqrts = 0.003;
  // Foothold process noise in swing: large enough that the foot state simply follows the
  // kinematics (per 1 ms step a variance of 0.1 m^2 against a measurement variance of
  // ~1e-5 m^2), so a swing foot carries no information into the base estimate.
  double foot_swing_noise_m_sqrts = 10.0;
  // Initial standard deviations around the pose and velocity given to reset() (per axis).
  double initial_position_m = 0.01;
  double initial_velocity_mps = 0.1;
  double initial_orientation_rad = 0.02;
  // 1: the feet are spheres that roll in stance (StarlETH's), and the kinematic
  // measurement takes the point that stays put; 0: point feet whose centre stays put.
  double foot_rolls = 1.0;
  // Slip gate: a foot in contact whose kinematic innovation is further than this from the
  // filter's prediction (its squared Mahalanobis distance, 3 degrees of freedom) is taken
  // to slide, and its foothold is re-anchored where the kinematics put it (the swing
  // noise over the step) instead of dragging the base along. 0: off. Without it a foot
  // landing alone on a slippery plank at 1.2 m/s read as the base moving 1.5 m sideways
  // and turning 0.45 rad in 25 ms (docs/results.md, session 22). 16 is p = 0.001: in the
  // shipped gaits' undisturbed 20 s roll-outs it fires at most twice (the pace, the
  // gallop), and a 1.2 m/s flying trot's planted feet stay below 1.
  double slip_gate_chi2 = 16.0;
  bool operator==(const EstimatorParams&) const = default;

  // An ideal IMU and ideal encoders (the filter still needs finite noise: it uses a floor).
  static EstimatorParams noiseless() {
    EstimatorParams p;
    p.gyro_noise_radps_sqrthz = p.gyro_bias_walk_radps2_sqrthz = p.gyro_bias_initial_radps = 0.0;
    p.accel_noise_mps2_sqrthz = p.accel_bias_walk_mps3_sqrthz = p.accel_bias_initial_mps2 = 0.0;
    p.joint_angle_noise_rad = p.joint_speed_noise_radps = 0.0;
    return p;
  }

  // What visit() walks (param::Visitable). Every figure is a standard deviation or a
  // density: non-negative; the upper ends are far beyond any real sensor.
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    using param::closed;
    using param::with_typical;
    f(std::string_view("gyro_noise_radps_sqrthz"), s.gyro_noise_radps_sqrthz, with_typical(closed(0.0, 0.1), 0.0, 0.01));
    f(std::string_view("gyro_bias_walk_radps2_sqrthz"), s.gyro_bias_walk_radps2_sqrthz,
      with_typical(closed(0.0, 0.01), 0.0, 1e-3));
    f(std::string_view("gyro_bias_initial_radps"), s.gyro_bias_initial_radps, with_typical(closed(0.0, 0.5), 0.0, 0.05));
    f(std::string_view("accel_noise_mps2_sqrthz"), s.accel_noise_mps2_sqrthz, with_typical(closed(0.0, 1.0), 0.0, 0.05));
    f(std::string_view("accel_bias_walk_mps3_sqrthz"), s.accel_bias_walk_mps3_sqrthz,
      with_typical(closed(0.0, 0.1), 0.0, 0.01));
    f(std::string_view("accel_bias_initial_mps2"), s.accel_bias_initial_mps2, with_typical(closed(0.0, 2.0), 0.0, 0.2));
    f(std::string_view("joint_angle_noise_rad"), s.joint_angle_noise_rad, with_typical(closed(0.0, 0.1), 0.0, 0.01));
    f(std::string_view("joint_speed_noise_radps"), s.joint_speed_noise_radps, with_typical(closed(0.0, 10.0), 0.0, 0.5));
    f(std::string_view("foot_position_noise_m"), s.foot_position_noise_m, with_typical(closed(0.0, 0.1), 0.0, 0.01));
    f(std::string_view("foot_contact_noise_m_sqrts"), s.foot_contact_noise_m_sqrts,
      with_typical(closed(0.0, 1.0), 0.0, 0.05));
    f(std::string_view("foot_swing_noise_m_sqrts"), s.foot_swing_noise_m_sqrts, with_typical(closed(0.0, 1000.0), 1.0, 100.0));
    f(std::string_view("initial_position_m"), s.initial_position_m, with_typical(closed(0.0, 10.0), 0.0, 0.1));
    f(std::string_view("initial_velocity_mps"), s.initial_velocity_mps, with_typical(closed(0.0, 10.0), 0.0, 1.0));
    f(std::string_view("initial_orientation_rad"), s.initial_orientation_rad, with_typical(closed(0.0, 3.2), 0.0, 0.2));
    f(std::string_view("foot_rolls"), s.foot_rolls, closed(0.0, 1.0));
    f(std::string_view("slip_gate_chi2"), s.slip_gate_chi2, with_typical(closed(0.0, 1e6), 4.0, 100.0));
  }
};

}  // namespace pronk::estimate
