// StateEstimator on synthetic data with a known truth: noiseless it reproduces the
// trajectory; with the default (ADIS16448-class) noise it tracks velocity and tilt,
// estimates the biases standing still, lets yaw and position drift (unobservable,
// Bloesch 2012 Sec. IV) but not tilt or the height above the feet, and ignores swing feet.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "estimator_run.h"

using namespace pronk;
using namespace pronk::estimate;
using namespace pronk::estimate::test_support;
using Eigen::Vector3d;

namespace {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

Motion standing() { return Motion{}; }

// A walking trot at 0.5 m/s with the body's usual motion: 1 cm bob, 1 cm sway, a few
// degrees of roll, pitch and yaw at the stride frequency.
Motion trotting(double speed = 0.5) {
  Motion m;
  m.velocity = Vector3d(speed, 0, 0);
  m.trot = true;
  m.frequency_hz = 1.0 / 0.6;
  m.bob_m = 0.01;
  m.sway_m = 0.01;
  m.roll_rad = 0.04;
  m.pitch_rad = 0.03;
  m.yaw_rad = 0.05;
  return m;
}

void print(const char* name, const RunErrors& e) {
  std::printf("[%s] v_rms %.4f m/s (body frame %.4f), v_max %.4f, tilt_max %.5f rad, |z|max %.4f m, above-feet max %.4f m, "
              "final pos err (%.4f %.4f %.4f), final rot err (%.5f %.5f %.5f), gyro bias err (%.2e %.2e %.2e), "
              "accel bias err (%.2e %.2e %.2e)\n",
              name, e.velocity_rms_mps, e.body_velocity_rms_mps, e.velocity_max_mps, e.tilt_max_rad, e.height_max_m, e.height_above_feet_max_m,
              e.final_position_error.x(), e.final_position_error.y(), e.final_position_error.z(),
              e.final_rotation_error.x(), e.final_rotation_error.y(), e.final_rotation_error.z(),
              e.final_gyro_bias_error.x(), e.final_gyro_bias_error.y(), e.final_gyro_bias_error.z(),
              e.final_accel_bias_error.x(), e.final_accel_bias_error.y(), e.final_accel_bias_error.z());
}

RunOptions noiseless(double seconds) {
  RunOptions o;
  o.seconds = seconds;
  o.sensors = o.filter = EstimatorParams::noiseless();
  o.settle_s = 0.0;
  return o;
}

RunOptions realistic(double seconds, std::uint64_t seed = 1) {
  RunOptions o;
  o.seconds = seconds;
  o.seed = seed;
  return o;
}

}  // namespace

TEST(StateEstimator, NoiselessStandingStaysAtTheTruth) {
  const RunErrors e = run_estimator(starleth(), standing(), noiseless(5.0));
  print("noiseless standing", e);
  EXPECT_LT(e.velocity_max_mps, 1e-6);
  EXPECT_LT(e.final_position_error.norm(), 1e-6);
  EXPECT_LT(e.final_rotation_error.norm(), 1e-6);
}

TEST(StateEstimator, NoiselessTrotIsTrackedToDiscretizationError) {
  // The synthetic IMU gives the exact step increments and the kinematics are exact, so
  // only the trapezoidal position integration (~1e-9 m per step) separates the filter
  // from the truth. This catches a touch-down or lift-off step whose foot motion leaks
  // into the base (that once biased the height by 0.4 mm per touch-down).
  const RunErrors e = run_estimator(starleth(), trotting(), noiseless(10.0));
  print("noiseless trot", e);
  EXPECT_LT(e.velocity_max_mps, 1e-5);
  EXPECT_LT(e.tilt_max_rad, 1e-6);
  EXPECT_LT(e.final_position_error.norm(), 1e-5);
  EXPECT_LT(std::abs(e.final_rotation_error.z()), 1e-6);
}

TEST(StateEstimator, StandingStillEstimatesTheBiases) {
  RunOptions o = realistic(30.0, 5);
  const RunErrors e = run_estimator(starleth(), standing(), o);
  print("standing biases", e);
  // Turn-on biases are 0.005 rad/s and 0.05 m/s^2 per axis (standard deviations). All
  // three gyro biases become known to a fifth of that: x and y through gravity, z
  // because the four planted feet hold the yaw. Of the accelerometer only the vertical
  // bias is observable at rest: a horizontal bias reads like a tilt of b/g (Bloesch
  // Sec. IV: the extra unobservable direction without rotation), so the tilt error is
  // bounded by the bias prior, 0.05 / 9.81 = 5 mrad per axis, not by zero.
  EXPECT_LT(e.final_gyro_bias_error.norm(), 1e-3);
  EXPECT_LT(std::abs(e.final_accel_bias_error.z()), 5e-3);
  EXPECT_LT(e.velocity_rms_mps, 0.005);
  EXPECT_LT(e.tilt_max_rad, 0.015);
  EXPECT_LT(e.height_max_m, 0.005);
}

TEST(StateEstimator, TrotTracksVelocityAndHeight) {
  const RunErrors e = run_estimator(starleth(), trotting(), realistic(20.0));
  print("trot 20 s", e);
  // Relative to its own heading the robot knows its velocity to 2 cm/s; in the world
  // frame the yaw drift (the unobserved share of the 0.005 rad/s turn-on gyro bias)
  // rotates the 0.5 m/s, adding up to a few cm/s.
  EXPECT_LT(e.body_velocity_rms_mps, 0.02);
  EXPECT_LT(e.velocity_rms_mps, 0.05);
  // Tilt: bounded by the accelerometer bias, as standing (b/g ~ 5 mrad per axis).
  EXPECT_LT(e.tilt_max_rad, 0.015);
  // The height above the stance feet, what the controller regulates, is measured.
  EXPECT_LT(e.height_above_feet_max_m, 0.005);
  // Absolute height is unobservable like x and y: each new foothold is placed with the
  // tilt error, so the height drifts by at most tilt x distance (10 m here), no faster.
  EXPECT_LT(e.height_max_m, 0.015 * 10.0);
}

TEST(StateEstimator, ConstantVelocityWithoutBodyMotion) {
  Motion m = trotting(0.8);
  m.bob_m = m.sway_m = m.roll_rad = m.pitch_rad = m.yaw_rad = 0.0;
  const RunErrors e = run_estimator(starleth(), m, realistic(20.0, 2));
  print("constant velocity 0.8", e);
  EXPECT_LT(e.body_velocity_rms_mps, 0.02);
  EXPECT_NEAR(e.final_estimate_velocity.x(), 0.8, 0.05);
}

TEST(StateEstimator, TiltIsCorrectedButYawIsNot) {
  // Started 36 mrad off in tilt and 100 mrad in yaw. The IMU has no turn-on biases
  // here (the filter does not know that: it keeps its priors), so that neither the
  // accelerometer bias limits the tilt nor the gyro bias moves the yaw: gravity pulls
  // the tilt back; nothing pulls the yaw (Bloesch Sec. IV).
  RunOptions o = realistic(20.0, 3);
  o.sensors.gyro_bias_initial_radps = 0.0;
  o.sensors.accel_bias_initial_mps2 = 0.0;
  o.reset_tilt_error = Vector3d(0.03, -0.02, 0.0);
  o.reset_yaw_error_rad = 0.1;
  const RunErrors e = run_estimator(starleth(), trotting(), o);
  print("wrong start tilt and yaw", e);
  EXPECT_LT(e.final_rotation_error.head<2>().norm(), 0.003);
  EXPECT_NEAR(e.final_rotation_error.z(), 0.1, 0.01);
}

TEST(StateEstimator, YawUncertaintyGrowsTiltUncertaintyDoesNot) {
  RunOptions o = realistic(40.0, 4);
  double yaw5 = 0, roll5 = 0;
  o.observe = [&](double t, const StateEstimator& est, const Sample&) {
    if (std::abs(t - 5.0) < 1e-9) {
      yaw5 = std::sqrt(est.covariance()(8, 8));
      roll5 = std::sqrt(est.covariance()(6, 6));
    }
  };
  double yaw40 = 0, roll40 = 0;
  RunOptions o2 = o;
  const RunErrors e = run_estimator(starleth(), trotting(), o);
  (void)e;
  // The covariance at the end, from a second run's last observation.
  o2.observe = [&](double t, const StateEstimator& est, const Sample&) {
    yaw40 = std::sqrt(est.covariance()(8, 8));
    roll40 = std::sqrt(est.covariance()(6, 6));
  };
  run_estimator(starleth(), trotting(), o2);
  std::printf("[yaw sigma] 5 s %.5f, 40 s %.5f; roll sigma 5 s %.5f, 40 s %.5f\n", yaw5, yaw40, roll5, roll40);
  EXPECT_GT(yaw40, 1.3 * yaw5);
  EXPECT_LT(roll40, 1.2 * roll5);
  EXPECT_GT(yaw40, 3 * roll40);
}

TEST(StateEstimator, SwingFeetDoNotCorruptTheEstimate) {
  // With the contact flags a swing foot's state follows its kinematics and tells the
  // base nothing; told that every foot is planted, the filter reads the swing feet's
  // motion as the base's and is far off.
  RunOptions o = realistic(10.0, 6);
  const RunErrors good = run_estimator(starleth(), trotting(), o);
  o.contact_always = true;
  const RunErrors bad = run_estimator(starleth(), trotting(), o);
  print("contact flags", good);
  print("every foot said to be in contact", bad);
  EXPECT_LT(good.body_velocity_rms_mps, 0.02);
  EXPECT_GT(bad.body_velocity_rms_mps, 5 * good.body_velocity_rms_mps);
}

namespace {

// The trot with LF sliding 12 cm forward in 0.1 s in the middle of a stance (a foot on a
// slippery plank; LF's stance of cycle 4 runs from 2.4 to 2.76 s).
Motion trotting_with_a_slip() {
  Motion m = trotting();
  m.slip_leg = 0;
  m.slip_start_s = 2.5;
  m.slip_duration_s = 0.1;
  m.slip_velocity = Vector3d(1.2, 0.0, 0.0);
  return m;
}

struct SlipRun {
  RunErrors errors;
  int slips = 0;                 // the estimator's count of re-anchored feet
  double position_error_max_m = 0.0;
  double yaw_error_max_rad = 0.0;
};

SlipRun run_with_slip_gate(const Motion& motion, double gate_chi2, std::uint64_t seed) {
  RunOptions o = realistic(4.0, seed);
  o.filter.slip_gate_chi2 = gate_chi2;
  SlipRun r;
  o.observe = [&r](double, const StateEstimator& est, const Sample& s) {
    const BaseEstimate b = est.estimate();
    r.slips = est.slips();
    r.position_error_max_m = std::max(r.position_error_max_m, (b.position - s.pose.translation()).norm());
    r.yaw_error_max_rad = std::max(r.yaw_error_max_rad, std::abs(rotation_error(b.orientation, s.pose.linear()).z()));
  };
  r.errors = run_estimator(starleth(), motion, o);
  return r;
}

}  // namespace

TEST(StateEstimator, TheSlipGateKeepsASlidingFootFromDraggingTheBase) {
  // Read as planted, the sliding foot's 12 cm pull the base along and turn it about the
  // other stance foot; gated, the foot is re-anchored and the base keeps the IMU's
  // estimate. The gate must not fire on the feet that do not slide.
  for (std::uint64_t seed : {3u, 11u}) {
    const SlipRun off = run_with_slip_gate(trotting_with_a_slip(), 0.0, seed);
    const SlipRun on = run_with_slip_gate(trotting_with_a_slip(), EstimatorParams{}.slip_gate_chi2, seed);
    const SlipRun no_slip = run_with_slip_gate(trotting(), EstimatorParams{}.slip_gate_chi2, seed);
    std::printf("[slip gate, seed %d] off: position error max %.4f m, yaw %.4f rad; on: %.4f m, %.4f rad, %d slips; "
                "without a slip: %d slips, %.4f m\n",
                static_cast<int>(seed), off.position_error_max_m, off.yaw_error_max_rad, on.position_error_max_m,
                on.yaw_error_max_rad, on.slips, no_slip.slips, no_slip.position_error_max_m);
    EXPECT_EQ(off.slips, 0);
    EXPECT_GT(off.position_error_max_m, 0.03);
    EXPECT_GT(on.slips, 0);
    EXPECT_LT(on.position_error_max_m, off.position_error_max_m / 3);
    EXPECT_LT(on.yaw_error_max_rad, off.yaw_error_max_rad / 3);
    EXPECT_LT(on.errors.body_velocity_rms_mps, 0.02);
    EXPECT_EQ(no_slip.slips, 0);
  }
}

TEST(StateEstimator, SameSeedSameEstimate) {
  const RunErrors a = run_estimator(starleth(), trotting(), realistic(2.0, 9));
  const RunErrors b = run_estimator(starleth(), trotting(), realistic(2.0, 9));
  EXPECT_EQ(a.final_position_error, b.final_position_error);
  EXPECT_EQ(a.final_rotation_error, b.final_rotation_error);
}

TEST(StateEstimator, CovarianceStaysSymmetricAndPositiveDefinite) {
  // The prediction is done block by block and the update keeps only the lower triangle
  // (state_estimator.cpp): over a noisy 20 s trot the covariance must stay exactly
  // symmetric and positive definite, and bounded after each update.
  RunOptions o = realistic(20.0, 3);
  double worst_asymmetry = 0.0, max_variance = 0.0;
  Covariance P_end = Covariance::Zero();
  o.observe = [&](double, const StateEstimator& est, const Sample&) {
    const Covariance& P = est.covariance();
    worst_asymmetry = std::max(worst_asymmetry, (P - P.transpose()).cwiseAbs().maxCoeff());
    max_variance = std::max(max_variance, P.diagonal().maxCoeff());
    P_end = P;
  };
  const RunErrors e = run_estimator(starleth(), trotting(), o);
  const double min_eigenvalue = Eigen::SelfAdjointEigenSolver<Covariance>(P_end).eigenvalues().minCoeff();
  std::printf("[covariance] asymmetry %.3g, min eigenvalue %.3g, max variance %.3g\n", worst_asymmetry,
              min_eigenvalue, max_variance);
  EXPECT_EQ(worst_asymmetry, 0.0);
  EXPECT_GT(min_eigenvalue, 0.0);
  EXPECT_LT(max_variance, 1.0);              // m^2, rad^2: nothing runs away in 20 s
  EXPECT_LT(e.body_velocity_rms_mps, 0.02);  // and the filter still tracks
}
