// Every hand-tuned preset walks 20 s on flat ground without falling, and its measured
// footfalls follow its APS pattern (issue 4).
#include <gtest/gtest.h>

#include <cmath>

#include "preset/preset.h"
#include "rollout/metrics.h"

using namespace pronk;

namespace {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

// Distance between two phases on the unit circle.
double phase_distance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

rollout::RolloutMetrics run_preset(const std::string& name) {
  const auto p = preset::load(std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / (name + ".json"));
  return rollout::run_rollout(starleth(), p.setup(), {20.0, true}).metrics;
}

class HandTunedPreset : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(HandTunedPreset, Runs20SecondsAndMatchesItsGaitPattern) {
  const auto m = run_preset(GetParam());
  ASSERT_FALSE(m.fell) << GetParam() << ": " << m.fall_reason << " at " << m.fall_time_s << " s";
  EXPECT_NEAR(m.seconds, 20.0, 1e-6);
  for (int leg = 0; leg < 4; ++leg) {
    const auto& f = m.legs[leg];
    EXPECT_NEAR(f.duty_factor, f.planned_duty_factor, 0.1) << GetParam() << " " << model::kLegNames[leg];
    EXPECT_LT(phase_distance(f.touchdown_lag, f.planned_touchdown_lag), 0.1)
        << GetParam() << " " << model::kLegNames[leg] << " lag " << f.touchdown_lag;
    EXPECT_GE(f.touchdowns_s.size(), 4u);
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, HandTunedPreset, ::testing::Values("static_walk", "walking_trot"));
// The optimizer's results (docs/results.md) hold to the same standard.
INSTANTIATE_TEST_SUITE_P(Optimized, HandTunedPreset,
                         ::testing::Values("flying_trot", "pronk", "bound", "pace", "running_trot"));

// The gallop grown from the bound (session 14): it keeps its touch-down lags to 0.05 of a
// cycle and its duty factors to 0.06 (measured 0.046 at most), flies, and needs far less
// friction than the 0.81 of the gallop before it (measured 0.285).
TEST(Presets, TransverseGallopKeepsItsLagsAndFlight) {
  const auto m = run_preset("transverse_gallop");
  ASSERT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_GT(m.flight_fraction, 0.04);   // measured 6.7 %
  EXPECT_LT(m.required_friction, 0.4);
  for (int leg = 0; leg < 4; ++leg) {
    const auto& f = m.legs[leg];
    EXPECT_LT(phase_distance(f.touchdown_lag, f.planned_touchdown_lag), 0.05) << model::kLegNames[leg];
    EXPECT_LT(std::abs(f.duty_factor - f.planned_duty_factor), 0.06) << model::kLegNames[leg];
  }
}

TEST(Presets, RediscoveredFlyingTrotFliesMoreThanItsStartWithinTheRobotsLimits) {
  // Issue 10: re-discovered under the real actuation and estimator from the running trot,
  // then taken off its joint stops by hand (docs/results.md, session 12).
  const auto p = preset::load(std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / "start" /
                              "flying_trot_robust_start.json");
  const auto start = rollout::run_rollout(starleth(), p.setup(), {20.0, true}).metrics;
  const auto best = run_preset("flying_trot");
  ASSERT_FALSE(start.fell) << start.fall_reason;
  ASSERT_FALSE(best.fell) << best.fall_reason;
  EXPECT_GT(best.flight_fraction, 1.15 * start.flight_fraction);   // measured 14.4 % against 9.4 %
  EXPECT_GT(best.flight_fraction_zero_force, 0.04);
  // Its hips at 0.47 m let the knees carry the load with the forces upright (session 14):
  // it needs less friction than the suite's slippery plank gives (measured 0.105).
  EXPECT_LT(best.required_friction, 0.2);
  EXPECT_NEAR(best.steady_speed_mps, 0.25, 0.1 * 0.25);
  EXPECT_LE(best.peak_torque_nm, 20.5);
  EXPECT_LE(best.peak_joint_speed_radps, 10.0);
  EXPECT_LE(best.peak_power_w, 180.0);
}

// Issue 10: the bound holds its planned hip heights in stance (within 3 cm on average,
// where the crouched bound before session 14 ran 8-9 cm below them) and its touch-down lags
// (0.05 of a cycle), flies, and needs far less friction than the 0.64 of that bound.
TEST(Presets, TheBoundKeepsItsHipHeightsAndLags) {
  const auto m = run_preset("bound");
  ASSERT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_LT(std::abs(m.hip_height_error_m[0]), 0.03) << "fore hips, mean error in stance";
  EXPECT_LT(std::abs(m.hip_height_error_m[1]), 0.03) << "hind hips, mean error in stance";
  for (int leg = 0; leg < 4; ++leg)
    EXPECT_LT(phase_distance(m.legs[leg].touchdown_lag, m.legs[leg].planned_touchdown_lag), 0.05) << model::kLegNames[leg];
  EXPECT_GT(m.flight_fraction, 0.05);     // measured 6.8 %
  EXPECT_LT(m.required_friction, 0.4);    // measured 0.305
  EXPECT_LE(m.peak_joint_speed_radps, 10.0);
  EXPECT_LE(m.peak_torque_nm, 20.5);
  EXPECT_LE(m.peak_power_w, 180.0);
}

TEST(Presets, OptimizedPronkHopsAllFourLegsTogether) {
  const auto m = run_preset("pronk");
  ASSERT_FALSE(m.fell);
  EXPECT_GT(m.flight_fraction, 0.2);
  EXPECT_GT(m.body_height_m[1], 0.46);   // hops above the 0.42 m standing height
  // The centre of mass rises well above its mean support height every stride, and the
  // feet leave the ground with no force at all for most of the planned flight.
  EXPECT_GT(m.hop_height_m, 0.06);
  EXPECT_GT(m.flight_fraction_zero_force, 0.5 * m.planned_flight_fraction);
  EXPECT_GT(m.cost_of_transport, 0.0);
  // All four legs touch down together: the same number of steps, lags near 0.
  for (int leg = 1; leg < 4; ++leg)
    EXPECT_LT(phase_distance(m.legs[leg].touchdown_lag, 0.0), 0.05) << model::kLegNames[leg];
}

TEST(Presets, WalkingTrotTracksTheCommandedSpeed) {
  const auto m = run_preset("walking_trot");
  ASSERT_FALSE(m.fell);
  // A walking trot keeps a foot on the ground: no hop, no flight; the estimator the
  // controller walks on stays within centimetres per second of the truth.
  EXPECT_LT(m.hop_height_m, 0.02);
  EXPECT_LT(m.flight_fraction_zero_force, 0.01);
  EXPECT_LT(m.estimate_velocity_rms_mps, 0.05);
  EXPECT_LT(std::abs(m.estimate_height_error_m), 0.03);
  EXPECT_GT(m.cost_of_transport, 0.01);
  EXPECT_LT(m.cost_of_transport, 3.0);
  EXPECT_LE(m.peak_torque_nm, 20.0 + 1e-9);
  EXPECT_NEAR(m.steady_command_mps, 0.25, 1e-9);
  EXPECT_NEAR(m.steady_speed_mps, 0.25, 0.25 * 0.25);
}

TEST(Presets, RunningTrotHasFlightPhases) {
  const auto m = run_preset("running_trot");
  ASSERT_FALSE(m.fell);
  // Planned: two flight phases of (0.5 - 0.43) of a cycle each; measured 10.1 % of the
  // time (the hand-tuned start flew 8.9 %), kept by the robust refinement's flight term.
  EXPECT_GT(m.flight_fraction, 0.09);
  EXPECT_GT(m.flight_fraction_zero_force, 0.04);
  // With hips at 0.46 / 0.45 m and the feet 3 cm under the body (session 14) it needs less
  // friction than the slippery plank gives (measured 0.16; 0.37 at 0.43 / 0.44 m).
  EXPECT_LT(m.required_friction, 0.2);
  EXPECT_NEAR(m.steady_speed_mps, 0.25, 0.25 * 0.25);
  EXPECT_LE(m.peak_torque_nm, 20.5);
  EXPECT_LE(m.peak_joint_speed_radps, 10.0);
  EXPECT_LE(m.peak_power_w, 180.0);
}
