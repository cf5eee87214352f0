// The roll-out metrics on synthetic contact sequences, where every figure is known in
// advance: a pronk (all feet together, a flight phase with a hop of known height) and a
// trot (diagonal pairs half a cycle apart, no flight). No physics: the recorder sees
// exactly the states written here.
#include <gtest/gtest.h>

#include <cmath>

#include "rollout/metrics.h"

using namespace pronk;

namespace {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

constexpr double kCycle = 0.5, kDt = 0.001, kSpeed = 0.2, kHop = 0.03, kFootApex = 0.05, kBaseZ = 0.40;

rollout::Setup setup_with(double duty, double lag_fore, double lag_pair, double lag_hind) {
  rollout::Setup s;
  s.gait.cycle_fore_s = s.gait.cycle_hind_s = kCycle;
  s.gait.duty_fore = s.gait.duty_hind = duty;
  s.gait.lag_fore = lag_fore;
  s.gait.lag_pair = lag_pair;
  s.gait.lag_hind = lag_hind;
  s.simulation.time_step_s = kDt;
  s.command.ramp_strides = 0;
  return s;
}

// Every foot down, carrying 60 N.
sim::RobotState on_four_loaded_feet() {
  sim::RobotState s;
  for (int leg = 0; leg < 4; ++leg) {
    s.feet[leg].contact = true;
    s.feet[leg].force = Eigen::Vector3d(0, 0, 60);
  }
  return s;
}

// Each leg's stance starts at its touch-down phase (LF 0) and lasts `duty`; in swing the
// foot rises to kFootApex. In `pronk` mode the base hops kHop in the flight phase (all
// feet up), and LF keeps 5 N on the ground for the first half of it (below the 10 N
// sensor threshold, but not zero force). Joint 0 gives 2 W throughout.
rollout::RolloutMetrics play(const rollout::Setup& setup, const std::array<double, 4>& touchdown_phase,
                             bool pronk, double seconds = 6.0) {
  rollout::MetricsRecorder rec(starleth(), setup);
  const double duty = setup.gait.duty_fore;
  sim::RobotState s;
  s.q.setZero();
  s.dq.setZero();
  s.tau.setZero();
  s.tau[0] = 1.0;
  s.dq[0] = 2.0;
  const long steps = std::lround(seconds / kDt);
  for (long i = 0; i < steps; ++i) {
    const double t = i * kDt;
    const double phase = std::fmod(t / kCycle, 1.0);
    double z = kBaseZ;
    if (pronk && phase >= duty) {
      const double u = (phase - duty) / (1.0 - duty) * 2.0 - 1.0;   // -1 .. 1 over the flight
      z += kHop * (1.0 - u * u);
    }
    s.time_s = t;
    s.base_pose = Eigen::Isometry3d::Identity();
    s.base_pose.translation() = Eigen::Vector3d(kSpeed * t, 0.0, z);
    s.base_orientation = Eigen::Quaterniond::Identity();
    s.base_linear_velocity = Eigen::Vector3d(kSpeed, 0.0, 0.0);
    s.com = s.base_pose * starleth().com(s.q);   // as World::read_state fills it
    for (int leg = 0; leg < 4; ++leg) {
      const double leg_phase = std::fmod(phase - touchdown_phase[leg] + 1.0, 1.0);
      auto& f = s.feet[leg];
      const double r = starleth().leg(leg).foot_radius_m;
      const bool stance = leg_phase < duty;
      f.contact = stance;
      f.force = Eigen::Vector3d(0, 0, stance ? 60.0 : 0.0);
      const double swing = stance ? 0.0 : (leg_phase - duty) / (1.0 - duty);
      f.position = Eigen::Vector3d(kSpeed * t, 0.0, r + kFootApex * std::sin(M_PI * swing));
      if (pronk && leg == 0 && !stance && swing < 0.5) {
        f.contact = true;
        f.force.z() = 5.0;
      }
    }
    rollout::MetricsSample x;
    x.gait_time_s = t;
    x.state = &s;
    x.command.forward_mps = kSpeed;
    rec.record(x);
  }
  rollout::MetricsEnd end;
  end.total_time_s = seconds;
  return rec.finish(end, 1.0);
}

}  // namespace

TEST(MetricsOnASyntheticPronk, FlightHopDutyLagsAndWork) {
  const auto m = play(setup_with(0.6, 0.0, 0.0, 0.0), {0.0, 0.0, 0.0, 0.0}, true);
  EXPECT_FALSE(m.fell);
  EXPECT_NEAR(m.mean_speed_mps, kSpeed, 1e-3);
  EXPECT_NEAR(m.steady_speed_mps, kSpeed, 1e-9);
  // Flight: 40 % of the time below the 10 N threshold, 20 % with no force at all.
  EXPECT_NEAR(m.flight_fraction, 0.4, 0.005);
  EXPECT_NEAR(m.flight_fraction_zero_force, 0.2, 0.005);
  EXPECT_NEAR(m.planned_flight_fraction, 0.4, 1e-9);
  // The hop: the centre of mass (with the base, the joints are still) rises 3 cm above its
  // height in support, in every evaluated stride.
  ASSERT_GE(m.hop_height_per_stride_m.size(), 8u);
  for (double h : m.hop_height_per_stride_m) EXPECT_NEAR(h, kHop, 1e-4);
  EXPECT_NEAR(m.hop_height_m, kHop, 1e-4);
  EXPECT_NEAR(m.foot_clearance_m, kFootApex, 1e-4);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(m.legs[leg].duty_factor, 0.6, 0.005) << leg;
    EXPECT_NEAR(std::remainder(m.legs[leg].touchdown_lag, 1.0), 0.0, 0.005) << leg;
  }
  EXPECT_NEAR(m.mean_stride_s, kCycle, 1e-6);
  // 2 W of positive work over the evaluated 4 s, 0.8 m travelled.
  const double weight = starleth().total_mass() * 9.81;
  EXPECT_NEAR(m.cost_of_transport, 2.0 * 4.0 / (weight * 0.8), 0.01 * 2.0 * 4.0 / (weight * 0.8));
  EXPECT_NEAR(m.peak_power_w, 2.0, 1e-12);
  EXPECT_NEAR(m.body_height_m[1] - m.body_height_m[0], kHop, 1e-4);
}

TEST(MetricsOnASyntheticTrot, DiagonalLagsAndNoFlight) {
  // Trot: RF and LH half a cycle after LF, RH with LF.
  const auto m = play(setup_with(0.5, 0.5, 0.5, 0.5), {0.0, 0.5, 0.5, 0.0}, false);
  EXPECT_NEAR(m.flight_fraction, 0.0, 0.005);
  EXPECT_NEAR(m.hop_height_m, 0.0, 1e-9);   // the base stays at one height
  const double expected_lag[4] = {0.0, 0.5, 0.5, 0.0};
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(m.legs[leg].duty_factor, 0.5, 0.005) << leg;
    EXPECT_NEAR(m.legs[leg].touchdown_lag, expected_lag[leg], 0.005) << leg;
    EXPECT_NEAR(m.legs[leg].planned_touchdown_lag, expected_lag[leg], 1e-9) << leg;
  }
}

TEST(MetricsOnASyntheticTrot, ABounceShorterThanTwentyMillisecondsIsNoNewFootfall) {
  rollout::Setup setup = setup_with(0.5, 0.5, 0.5, 0.5);
  rollout::MetricsRecorder rec(starleth(), setup);
  sim::RobotState s = on_four_loaded_feet();
  // LF: down, up for 10 ms (a bounce), down again, then a real 100 ms swing.
  for (long i = 0; i < 3000; ++i) {
    const double t = i * kDt;
    const bool lf_up = (t >= 1.50 && t < 1.51) || (t >= 2.0 && t < 2.1);
    s.feet[0].contact = !lf_up;
    s.feet[0].force.z() = lf_up ? 0.0 : 60.0;
    rollout::MetricsSample x;
    x.gait_time_s = t;
    x.state = &s;
    rec.record(x);
  }
  const auto m = rec.finish(rollout::MetricsEnd{}, 1.0);
  ASSERT_EQ(m.legs[0].touchdowns_s.size(), 1u);   // the one after the real swing
  EXPECT_NEAR(m.legs[0].touchdowns_s[0], 2.1, 1e-9);
  EXPECT_EQ(m.legs[0].liftoffs_s.size(), 1u);
}

// The required friction: LF's |F_t| / F_n runs evenly over [0, 0.4) (so its 95th
// percentile is 0.38); the other feet touch with 15 N, below the loaded-foot share of the
// weight, and a ratio of 1 that must not count.
TEST(MetricsOnASyntheticTrot, RequiredFrictionIsThe95thPercentileOfTheLoadedFeetsRatio) {
  rollout::Setup setup = setup_with(0.5, 0.5, 0.5, 0.5);
  ASSERT_GT(0.1 * starleth().total_mass() * 9.81, 15.0);
  ASSERT_LT(0.1 * starleth().total_mass() * 9.81, 60.0);
  rollout::MetricsRecorder rec(starleth(), setup);
  sim::RobotState s;
  for (int leg = 0; leg < 4; ++leg) {
    s.feet[leg].contact = true;
    s.feet[leg].force = leg == 0 ? Eigen::Vector3d(0, 0, 60) : Eigen::Vector3d(15, 0, 15);
  }
  for (long i = 0; i < 5000; ++i) {
    const double ratio = 0.4 * static_cast<double>(i % 400) / 400.0;
    s.feet[0].force.head<2>() = 60.0 * ratio * Eigen::Vector2d(0.6, 0.8);   // any direction
    rollout::MetricsSample x;
    x.gait_time_s = i * kDt;
    x.state = &s;
    rec.record(x);
  }
  const auto m = rec.finish(rollout::MetricsEnd{}, 1.0);
  EXPECT_NEAR(m.required_friction, 0.38, 0.006);
  // Nothing loaded: nothing required.
  rollout::MetricsRecorder none(starleth(), setup);
  for (long i = 0; i < 2000; ++i) {
    rollout::MetricsSample x;
    x.gait_time_s = i * kDt;
    x.state = &s;
    s.feet[0].force = Eigen::Vector3d(15, 0, 15);
    none.record(x);
  }
  EXPECT_EQ(none.finish(rollout::MetricsEnd{}, 1.0).required_friction, 0.0);
}

// The hip heights against the plan: only legs in planned stance count, each as its HAA
// joint over its own foot's ground; a swing foot in the air changes nothing.
TEST(MetricsOnASyntheticTrot, HipHeightErrorIsMeasuredAgainstThePlanInStance) {
  rollout::Setup setup = setup_with(0.5, 0.5, 0.5, 0.5);
  rollout::MetricsRecorder rec(starleth(), setup);
  motion::MotionPlan plan;
  plan.body.hip_height_fore_m = 0.40;
  plan.body.hip_height_hind_m = 0.38;
  const bool stance[4] = {true, false, false, true};   // LF and RH down
  for (int leg = 0; leg < 4; ++leg) plan.legs[leg].state = stance[leg] ? gait::LegState::Stance : gait::LegState::Swing;
  sim::RobotState s;
  s.base_pose = Eigen::Isometry3d::Identity();
  s.base_pose.translation() = Eigen::Vector3d(0, 0, 0.42);
  const double ground = 0.05;   // on a 5 cm step: heights are over the feet's ground
  for (int leg = 0; leg < 4; ++leg) {
    s.feet[leg].contact = stance[leg];
    s.feet[leg].force = Eigen::Vector3d(0, 0, stance[leg] ? 60.0 : 0.0);
    s.feet[leg].position = Eigen::Vector3d(0, 0, stance[leg] ? ground + starleth().leg(leg).foot_radius_m : 0.2);
  }
  for (long i = 0; i < 3000; ++i) {
    rollout::MetricsSample x;
    x.gait_time_s = i * kDt;
    x.state = &s;
    x.plan = i % 2 == 0 ? &plan : nullptr;   // a control tick every other step
    rec.record(x);
  }
  const auto m = rec.finish(rollout::MetricsEnd{}, 1.0);
  const double lf_hip = 0.42 + starleth().leg(0).joints[0].origin.z() - ground;
  const double rh_hip = 0.42 + starleth().leg(3).joints[0].origin.z() - ground;
  EXPECT_NEAR(m.hip_height_error_m[0], lf_hip - 0.40, 1e-9);
  EXPECT_NEAR(m.hip_height_error_m[1], rh_hip - 0.38, 1e-9);
  // No plan seen: no error claimed.
  rollout::MetricsRecorder none(starleth(), setup);
  rollout::MetricsSample x;
  x.state = &s;
  none.record(x);
  EXPECT_EQ(none.finish(rollout::MetricsEnd{}, 1.0).hip_height_error_m[0], 0.0);
}

// The turning radius is the path's: a body that surges back and forth along its heading
// within every stride (a bound) but turns on the spot has a radius near zero, and one that
// surges while it runs a 1 m circle has that circle's. An instantaneous-speed radius reads
// the first as a 0.48 m circle.
TEST(MetricsOnASyntheticTurn, TheRadiusIsThePathsNotTheSurges) {
  constexpr double kYawRate = 0.5, kSurge = 0.03;   // surge: +-3 cm along the heading each stride
  for (double radius : {0.0, 1.0}) {
    rollout::Setup setup = setup_with(0.5, 0.5, 0.5, 0.5);
    rollout::MetricsRecorder rec(starleth(), setup);
    sim::RobotState s = on_four_loaded_feet();
    for (long i = 0; i < 10000; ++i) {
      const double t = i * kDt, yaw = kYawRate * t, w = 2 * M_PI / kCycle;
      const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw)), left(-std::sin(yaw), std::cos(yaw));
      // On a circle about (0, radius): position radius * (sin yaw, 1 - cos yaw), moving along the heading.
      const Eigen::Vector2d on_circle = radius * Eigen::Vector2d(std::sin(yaw), 1.0 - std::cos(yaw));
      const Eigen::Vector2d xy = on_circle + kSurge * std::sin(w * t) * heading;
      const Eigen::Vector2d v = radius * kYawRate * heading + kSurge * w * std::cos(w * t) * heading +
                                kSurge * std::sin(w * t) * kYawRate * left;
      s.base_pose = Eigen::Isometry3d::Identity();
      s.base_pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      s.base_pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), kBaseZ);
      s.base_linear_velocity = Eigen::Vector3d(v.x(), v.y(), 0.0);
      s.base_angular_velocity = Eigen::Vector3d(0, 0, kYawRate);
      rollout::MetricsSample x;
      x.gait_time_s = t;
      x.state = &s;
      x.command.forward_mps = radius * kYawRate;
      x.command.yaw_rate_radps = kYawRate;
      rec.record(x);
    }
    const auto m = rec.finish(rollout::MetricsEnd{}, 1.0);
    EXPECT_NEAR(m.steady_yaw_rate_radps, kYawRate, 1e-9) << radius;
    // The chord of a stride's 0.25 rad of arc is 0.26 % shorter than the arc.
    EXPECT_NEAR(m.turning_radius_m, radius, 0.01) << radius;
  }
}
