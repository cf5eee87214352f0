// Closed-loop locomotion of the default walking trot: tracking, robustness to pushes,
// an unperceived step and sensor noise, and determinism.
#include <gtest/gtest.h>

#include <cstring>

#include "rollout/metrics.h"

using namespace pronk;
using namespace pronk::rollout;

namespace {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

rollout::Setup walking_trot() {
  rollout::Setup s;   // the defaults are starleth.md's walking trot
  s.command.forward_end_mps = 0.25;
  s.command.ramp_strides = 4;
  return s;
}

// Runs `seconds` of gait, calling `disturb(sim)` before every step.
template <class F>
RolloutMetrics run(Simulation& sim, double seconds, F disturb) {
  MetricsRecorder rec(sim);
  const long steps = std::lround((sim.setup().simulation.settle_s + seconds) / sim.setup().simulation.time_step_s);
  for (long i = 0; i < steps && !sim.fall().fell; ++i) {
    disturb(sim);
    sim.step();
    rec.record(sim);
  }
  return rec.finish(sim, 1.0);
}

}  // namespace

TEST(Locomotion, StandsTwentySecondsAtTheDesiredHeightWithoutDrifting) {
  rollout::Setup s;
  s.gait.duty_fore = s.gait.duty_hind = 1.0;   // stand
  // The estimator's tilt error (an accelerometer bias reads as a tilt of b/g) tilts the
  // gravity compensation: a velocity damper alone lets the body creep. A standing robot
  // holds its body over its feet in the heading axis too (presets/stand.json).
  s.control.vmc.heading.kp = 300.0;
  Simulation sim(starleth(), s);
  const double desired = s.motion.hip_height_fore_m;   // hips at the base origin
  model::Vec3 start = model::Vec3::Zero();
  double worst_height_error = 0, worst_drift = 0;
  const auto m = run(sim, 22.0, [&](Simulation& x) {
    const double t = x.gait_time_s();
    const model::Vec3 p = x.state().base_pose.translation();
    if (t < 2.0) {
      start = p;   // two seconds to rise from the settle pose
      return;
    }
    worst_height_error = std::max(worst_height_error, std::abs(p.z() - desired));
    worst_drift = std::max(worst_drift, (p - start).head<2>().norm());
  });
  ASSERT_FALSE(m.fell) << m.fall_reason;
  EXPECT_LT(worst_height_error, 0.01);
  EXPECT_LT(worst_drift, 0.02);
  for (const auto& f : sim.state().feet) EXPECT_TRUE(f.contact);
}

TEST(Locomotion, TrotSurvivesALateralPush) {
  Simulation sim(starleth(), walking_trot());
  double y_before = 0, vy_peak = 0;
  const auto m = run(sim, 10.0, [&](Simulation& s) {
    const double t = s.gait_time_s();
    if (t < 4.0) y_before = s.state().base_pose.translation().y();
    s.world().set_base_push(t >= 4.0 && t < 4.2 ? model::Vec3(0, 60, 0) : model::Vec3::Zero());
    vy_peak = std::max(vy_peak, s.state().base_linear_velocity.y());
  });
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_NEAR(m.seconds, 10.0, 0.01);
  // The push really acted: 12 N s on 26.8 kg.
  EXPECT_GT(vy_peak, 0.2);
  EXPECT_GT(sim.state().base_pose.translation().y() - y_before, 0.02);
}

TEST(Locomotion, TrotWalksOverAnUnperceivedFiveCentimetreStep) {
  // Where the step stands against the footfalls decides whether a knee catches its edge,
  // so the trot meets it at eight places from 0.5 to 0.9 m ahead. Measured with the
  // estimator in the loop (issue 10): it trips at 0.6 and 0.7 m (a knee on the edge), and
  // with ideal sensing at 0.65 m, so the walking trot's step climbing is not yet robust
  // everywhere. This holds the line at what it does now: at least 6 of 8, each climber
  // with all four feet on the platform at the end.
  int climbed = 0;
  std::string failures;
  for (double ahead : {0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.9}) {
    Simulation sim(starleth(), walking_trot());
    sim.world().add_terrain_box({model::Vec3(ahead + 2.0, 0, 0.025), model::Vec3(2.0, 1.0, 0.025), 0.0, 0.8, false});
    const auto m = run(sim, 10.0, [](Simulation&) {});
    bool up = !m.fell && std::abs(m.seconds - 10.0) < 0.01;
    for (const auto& f : sim.state().feet) up = up && f.position.z() > 0.05 + 0.02;
    climbed += up;
    if (!up) failures += " " + std::to_string(ahead) + " m: " + (m.fell ? m.fall_reason : std::string("not on top"));
  }
  EXPECT_GE(climbed, 6) << failures;
}

TEST(Locomotion, TrotSurvivesSensorNoise) {
  rollout::Setup s = walking_trot();
  s.simulation.sensor = SensorNoise::robot_like();
  s.simulation.seed = 7;
  Simulation sim(starleth(), s);
  const auto m = run(sim, 10.0, [](Simulation&) {});
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_GT(m.forward_distance_m, 1.0);
}

// The stress suite's white jitter of the base position reaches the swing feet's targets
// and whips the shanks; the controller's position filter keeps it out.
TEST(Locomotion, ThePositionFilterCalmsTheJointsUnderSensorNoise) {
  rollout::Setup s = walking_trot();
  s.simulation.sensor = SensorNoise::robot_like();
  s.simulation.seed = 7;
  const auto raw = run_rollout(starleth(), s, {8.0, true}).metrics;
  s.control.base_position_filter_s = 0.02;
  const auto filtered = run_rollout(starleth(), s, {8.0, true}).metrics;
  ASSERT_FALSE(raw.fell) << raw.fall_reason;
  ASSERT_FALSE(filtered.fell) << filtered.fall_reason;
  EXPECT_LT(filtered.peak_joint_speed_radps, raw.peak_joint_speed_radps - 1.0)
      << raw.peak_joint_speed_radps << " -> " << filtered.peak_joint_speed_radps;
  EXPECT_LT(filtered.peak_power_w, raw.peak_power_w);
  // It smooths the position only: the gait still runs its speed.
  EXPECT_NEAR(filtered.steady_speed_mps, raw.steady_speed_mps, 0.03);
}

TEST(Locomotion, SameSetupAndSeedGiveBitIdenticalRollouts) {
  rollout::Setup s = walking_trot();
  s.simulation.sensor = SensorNoise::robot_like();
  const auto a = run_rollout(starleth(), s, {3.0, true}).metrics;
  const auto b = run_rollout(starleth(), s, {3.0, true}).metrics;
  EXPECT_EQ(std::memcmp(&a.distance_m, &b.distance_m, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.effort.torque_squared, &b.effort.torque_squared, sizeof(double)), 0);
  EXPECT_EQ(a.legs[2].touchdowns_s, b.legs[2].touchdowns_s);
  // A different noise seed gives a different roll-out.
  s.simulation.seed = 2;
  const auto c = run_rollout(starleth(), s, {3.0, true}).metrics;
  EXPECT_NE(a.effort.torque_squared, c.effort.torque_squared);
}

TEST(Locomotion, FallIsDetectedAndReported) {
  Simulation sim(starleth(), walking_trot());
  // 600 N sideways for 0.3 s: no controller recovers from 180 N s.
  const auto m = run(sim, 5.0, [](Simulation& s) {
    const double t = s.gait_time_s();
    s.world().set_base_push(t >= 1.0 && t < 1.3 ? model::Vec3(0, 600, 0) : model::Vec3::Zero());
  });
  EXPECT_TRUE(m.fell);
  EXPECT_FALSE(m.fall_reason.empty());
  EXPECT_GT(m.fall_time_s, 1.0);
  EXPECT_LT(m.seconds, 5.0);
}
