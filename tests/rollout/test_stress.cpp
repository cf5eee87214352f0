// The robustness suite and its scenarios: the documented set of names, results that do not
// depend on the thread count, a payload that changes the robot's mass, obstacles that are
// met, and a disturbance strong enough to make a robot fall (so the suite can fail).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stop_token>
#include <vector>

#include "optimize/robust.h"
#include "preset/preset.h"
#include "rollout/stress.h"

using namespace pronk;

namespace {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

rollout::Setup walking_trot() {
  return preset::load(std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / "walking_trot.json").setup();
}

}  // namespace

TEST(StressSuite, HasTheDocumentedScenarios) {
  const auto suite = rollout::stress_suite(walking_trot(), {10.0, 5, 1});
  std::vector<std::string> names;
  for (const auto& s : suite) names.push_back(s.name);
  const std::vector<std::string> expected = {
      "nominal",         "push_front_early", "push_front_late",  "push_back_early", "push_back_late",
      "push_left_early", "push_left_late",   "push_right_early", "push_right_late", "step_up_5cm",
      "step_down_5cm",   "slippery_plank",   "low_friction_0.4", "payload_3kg",     "noise_seed_1",
      "noise_seed_2",    "noise_seed_3",     "noise_seed_4",     "noise_seed_5",    "extra_delay_1_tick"};
  EXPECT_EQ(names, expected);
  // Pushes at two different phases of the same stride, 60 N for 0.2 s.
  const double T = walking_trot().gait.cycle_fore_s;
  EXPECT_NEAR(suite[2].pushes[0].start_gait_s - suite[1].pushes[0].start_gait_s, 0.5 * T, 1e-9);
  EXPECT_DOUBLE_EQ(suite[1].pushes[0].force_heading_n.norm(), 60.0);
  EXPECT_DOUBLE_EQ(suite[1].pushes[0].duration_s, 0.2);
  EXPECT_LT(suite[1].pushes[0].force_heading_n.x(), 0.0);   // from the front
  EXPECT_DOUBLE_EQ(suite.back().extra_delay_s, 0.0025);
}

// --severity: every sized scenario grows (or the frictions shrink) by the factor and its
// name says the new size; the default (1) is HasTheDocumentedScenarios' suite.
TEST(StressSuite, TheSeverityScalesEverySizedScenario) {
  rollout::StressOptions o{10.0, 1, 1};
  const auto plain = rollout::stress_suite(walking_trot(), o);
  o.severity = 2.0;
  const auto hard = rollout::stress_suite(walking_trot(), o);
  ASSERT_EQ(plain.size(), hard.size());
  // Scenario by scenario, in the same order: every size doubled, every friction halved,
  // the timing and the kind of disturbance unchanged.
  for (std::size_t i = 0; i < plain.size(); ++i) {
    const rollout::Scenario &a = plain[i], &b = hard[i];
    EXPECT_EQ(b.terrain, a.terrain) << a.name;
    if (a.terrain == rollout::TerrainKind::StepUp || a.terrain == rollout::TerrainKind::StepDown)
      EXPECT_DOUBLE_EQ(b.terrain_height_m, 2.0 * a.terrain_height_m) << a.name;
    if (a.terrain == rollout::TerrainKind::Plank) {
      EXPECT_DOUBLE_EQ(b.terrain_height_m, a.terrain_height_m) << a.name;   // the plank's thickness stays
      EXPECT_DOUBLE_EQ(b.plank_friction, a.plank_friction / 2.0) << a.name;
    }
    ASSERT_EQ(b.ground_friction.has_value(), a.ground_friction.has_value()) << a.name;
    if (a.ground_friction) EXPECT_DOUBLE_EQ(*b.ground_friction, *a.ground_friction / 2.0) << a.name;
    EXPECT_DOUBLE_EQ(b.payload_kg, 2.0 * a.payload_kg) << a.name;
    EXPECT_EQ(b.sensor_noise, a.sensor_noise) << a.name;
    if (a.sensor_noise) EXPECT_DOUBLE_EQ(b.noise_scale, 2.0 * a.noise_scale) << a.name;
    EXPECT_DOUBLE_EQ(b.extra_delay_s, 2.0 * a.extra_delay_s) << a.name;
    ASSERT_EQ(b.pushes.size(), a.pushes.size()) << a.name;
    for (std::size_t k = 0; k < a.pushes.size(); ++k) {
      EXPECT_DOUBLE_EQ(b.pushes[k].start_gait_s, a.pushes[k].start_gait_s) << a.name;
      EXPECT_TRUE(b.pushes[k].force_heading_n.isApprox(2.0 * a.pushes[k].force_heading_n)) << a.name;
    }
  }
  const auto find = [&hard](const std::string& name) -> const rollout::Scenario& {
    const auto it = std::find_if(hard.begin(), hard.end(), [&](const auto& s) { return s.name == name; });
    EXPECT_NE(it, hard.end()) << name;
    return it == hard.end() ? hard.front() : *it;
  };
  EXPECT_DOUBLE_EQ(find("push_left_late").pushes.at(0).force_heading_n.norm(), 120.0);
  EXPECT_DOUBLE_EQ(find("step_up_10cm").terrain_height_m, 0.10);
  EXPECT_DOUBLE_EQ(find("step_down_10cm").terrain_height_m, 0.10);
  EXPECT_DOUBLE_EQ(find("slippery_plank").plank_friction, 0.1);
  EXPECT_DOUBLE_EQ(*find("low_friction_0.2").ground_friction, 0.2);
  EXPECT_DOUBLE_EQ(find("payload_6kg").payload_kg, 6.0);
  EXPECT_DOUBLE_EQ(find("noise_seed_1").noise_scale, 2.0);
  EXPECT_DOUBLE_EQ(find("extra_delay_2_tick").extra_delay_s, 0.005);
  // --only takes a scaled scenario by either name.
  o.only = {"step_up_5cm", "low_friction_0.2"};
  const auto picked = rollout::stress_suite(walking_trot(), o);
  ASSERT_EQ(picked.size(), 2u);
  EXPECT_EQ(picked[0].name, "step_up_10cm");
  EXPECT_EQ(picked[1].name, "low_friction_0.2");
  o.only.clear();
  for (double bad : {0.05, 5.5, std::nan("")}) {
    o.severity = bad;
    EXPECT_THROW(rollout::stress_suite(walking_trot(), o), std::invalid_argument) << bad;
  }
}

TEST(StressSuite, SameReportOnOneAndTwoThreads) {
  rollout::StressOptions o{3.0, 2, 1};
  const auto one = rollout::run_stress(starleth(), walking_trot(), o);
  o.threads = 2;
  const auto two = rollout::run_stress(starleth(), walking_trot(), o);
  ASSERT_EQ(one.entries.size(), two.entries.size());
  for (std::size_t i = 0; i < one.entries.size(); ++i) {
    EXPECT_EQ(one.entries[i].survived, two.entries[i].survived) << one.entries[i].name;
    EXPECT_EQ(one.entries[i].mean_speed_mps, two.entries[i].mean_speed_mps) << one.entries[i].name;
    EXPECT_EQ(one.entries[i].min_body_height_m, two.entries[i].min_body_height_m) << one.entries[i].name;
  }
  EXPECT_EQ(one.score, two.score);
}

TEST(Scenario, AStrongPushMakesTheRobotFall) {
  rollout::Scenario s;
  s.name = "shove";
  s.pushes.push_back({1.0, 0.3, Eigen::Vector3d(0, 600.0, 0)});
  const auto r = rollout::run_scenario(starleth(), walking_trot(), s, 4.0);
  EXPECT_TRUE(r.metrics.fell);
  EXPECT_FALSE(r.metrics.fall_reason.empty());
  const auto calm = rollout::run_scenario(starleth(), walking_trot(), rollout::Scenario{}, 4.0);
  EXPECT_FALSE(calm.metrics.fell) << calm.metrics.fall_reason;
}

// A noise-free scenario takes off the noise its setup carries (the optimizer's stage
// noise), and only that: the roll-out is the noise-free setup's to the last bit.
TEST(Scenario, ANoiseFreeScenarioRunsTheSetupWithoutItsSensorNoise) {
  rollout::Setup noisy = walking_trot();
  noisy.simulation.sensor = rollout::SensorNoise::robot_like();   // same seed: the IMU's and encoders' own noise alike
  rollout::Scenario clean;
  clean.noise_free = true;
  const auto quiet = rollout::run_scenario(starleth(), walking_trot(), rollout::Scenario{}, 3.0);
  const auto noisy_run = rollout::run_scenario(starleth(), noisy, rollout::Scenario{}, 3.0);
  const auto cleaned = rollout::run_scenario(starleth(), noisy, clean, 3.0);
  EXPECT_NE(noisy_run.metrics.peak_joint_speed_radps, quiet.metrics.peak_joint_speed_radps);
  EXPECT_EQ(cleaned.metrics.peak_joint_speed_radps, quiet.metrics.peak_joint_speed_radps);
  EXPECT_EQ(cleaned.metrics.forward_distance_m, quiet.metrics.forward_distance_m);
}

TEST(Scenario, StepUpIsReachedAndClimbed) {
  rollout::Scenario s;
  s.terrain = rollout::TerrainKind::StepUp;
  s.terrain_height_m = 0.05;
  const auto r = rollout::run_scenario(starleth(), walking_trot(), s, 10.0);
  EXPECT_TRUE(r.obstacle_reached);
  EXPECT_FALSE(r.metrics.fell) << r.metrics.fall_reason;
  // On top of the step the body is higher than it ever was on flat ground.
  EXPECT_GT(r.metrics.body_height_m[1], 0.41 + 0.03);
}

TEST(StressSuite, AGaitCommandedForwardThatNeverReachesTheObstacleHasNotSurvivedIt) {
  // The standing preset (all four feet always down) commanded forward: it does not fall and
  // does not move, so it meets neither the step nor the plank. In place (no command) the
  // same scenarios pass: there was nothing to reach.
  rollout::Setup stand = preset::load(std::string(PRONK_SOURCE_DIR) + "/presets/stand.json").setup();
  rollout::StressOptions o{4.0, 1, 1};
  o.only = {"step_up_5cm", "slippery_plank", "nominal"};
  const auto still = rollout::run_stress(starleth(), stand, o);
  ASSERT_EQ(still.entries.size(), 3u);
  for (const auto& e : still.entries) EXPECT_TRUE(e.survived) << e.name;
  stand.command.forward_end_mps = 0.3;
  const auto commanded = rollout::run_stress(starleth(), stand, o);
  ASSERT_EQ(commanded.entries.size(), 3u);
  for (const auto& e : commanded.entries) {
    if (!e.has_obstacle) {
      EXPECT_TRUE(e.survived) << e.name;   // nominal: no obstacle to miss
      continue;
    }
    EXPECT_FALSE(e.survived) << e.name;
    EXPECT_TRUE(e.missed_obstacle) << e.name;
    EXPECT_LT(e.fall_time_s, 0.0) << e.name;   // it did not fall
    EXPECT_NE(e.fall_reason.find("never reached the obstacle"), std::string::npos) << e.fall_reason;
  }
  EXPECT_NEAR(commanded.score, 1.0 / 3.0, 1e-12);
}

TEST(Scenario, PayloadAddsMassOffCentre) {
  const auto heavy = starleth().with_payload(3.0, {0.1, 0.06, 0.08});
  EXPECT_NEAR(heavy.total_mass(), starleth().total_mass() + 3.0, 1e-9);
  EXPECT_GT(heavy.base().com.x(), starleth().base().com.x());
  EXPECT_GT(heavy.base().inertia(2, 2), starleth().base().inertia(2, 2));
}

// The virtual model's integral action (control/load_integral.h) holds an unknown payload
// up. One and a half times the suite's (4.5 kg, off the trunk's centre) sinks the walking
// trot's hips 11-13 cm under its PD gains alone, and its knees reach their torque limit
// (it falls after 8.7 s of the stress suite's 10). With ki = kp per axis (an integral time
// of 1 s) and a 2 cm band, the hips come back to within the band (and a little) of their
// planned height. In both engines.
TEST(Scenario, TheLoadIntegralHoldsAnUnknownPayloadUp) {
  rollout::Scenario heavy;   // the suite's payload at severity 1.5
  heavy.payload_kg = 1.5 * starleth().figures().payload_kg;
  heavy.payload_offset_m = starleth().figures().payload_offset_m;
  ASSERT_DOUBLE_EQ(heavy.payload_kg, 4.5);
  for (const auto engine : {sim::EngineKind::Bullet, sim::EngineKind::MuJoCo}) {
    if (engine == sim::EngineKind::MuJoCo && !sim::mujoco_available()) continue;
    rollout::Setup pd = walking_trot();   // shipped with the integral on: take it off
    pd.simulation.engine = engine;
    pd.control.vmc.ki_vertical = pd.control.vmc.ki_roll = pd.control.vmc.ki_pitch = 0.0;
    rollout::Setup pid = pd;
    auto& v = pid.control.vmc;
    v.ki_vertical = v.vertical.kp;
    v.ki_roll = v.roll.kp;
    v.ki_pitch = v.pitch.kp;
    v.integral_band_m = 0.02;
    v.integral_band_rad = 0.05;
    const auto sunk = rollout::run_scenario(starleth(), pd, heavy, 8.0).metrics;
    const auto held = rollout::run_scenario(starleth(), pid, heavy, 8.0).metrics;
    const std::string name(sim::engine_name(engine));
    EXPECT_FALSE(held.fell) << name << ": " << held.fall_reason;
    for (int pair = 0; pair < 2; ++pair) {
      EXPECT_LT(sunk.hip_height_error_m[pair], -0.04) << name << " pair " << pair;
      EXPECT_GT(held.hip_height_error_m[pair], -0.02 - 0.01) << name << " pair " << pair;
      EXPECT_GT(held.hip_height_error_m[pair], sunk.hip_height_error_m[pair] + 0.03) << name << " pair " << pair;
    }
    // Unloaded, the walking trot's own height error (under 1 cm) stays inside the band: the
    // roll-out is the PD's, to the last bit.
    const auto free_pd = rollout::run_scenario(starleth(), pd, rollout::Scenario{}, 8.0).metrics;
    const auto free_pid = rollout::run_scenario(starleth(), pid, rollout::Scenario{}, 8.0).metrics;
    EXPECT_EQ(free_pid.forward_distance_m, free_pd.forward_distance_m) << name;
    EXPECT_EQ(free_pid.hip_height_error_m, free_pd.hip_height_error_m) << name;
  }
}

TEST(RobustSampling, CrossEngineRunsEverySecondRolloutInTheOtherEngineWithTheSameDraws) {
  optimize::ScenarioSampling s;
  s.rollouts = 6;
  const auto plain = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  s.cross_engine = 1;
  const auto mixed = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  ASSERT_EQ(mixed.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_FALSE(plain[k].engine);
    if (k % 2 == 1)
      EXPECT_EQ(mixed[k].engine, sim::EngineKind::MuJoCo) << k;
    else
      EXPECT_FALSE(mixed[k].engine) << k;
    EXPECT_EQ(mixed[k].payload_kg, plain[k].payload_kg);
    EXPECT_EQ(mixed[k].pushes.size(), plain[k].pushes.size());
    EXPECT_EQ(mixed[k].terrain, plain[k].terrain);
  }
  rollout::Setup in_mujoco = walking_trot();
  in_mujoco.simulation.engine = sim::EngineKind::MuJoCo;
  EXPECT_EQ(optimize::sample_scenarios(s, in_mujoco, 3, 7, 1.0, 1.0)[1].engine, sim::EngineKind::Bullet);
}

TEST(RobustSampling, SameScenariosForTheSameSeedAndGeneration) {
  optimize::ScenarioSampling s;
  s.rollouts = 6;
  const auto a = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  const auto b = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  const auto c = optimize::sample_scenarios(s, walking_trot(), 3, 8, 1.0, 1.0);
  ASSERT_EQ(a.size(), 6u);
  bool differs = false;
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(a[k].payload_kg, b[k].payload_kg);
    EXPECT_EQ(a[k].noise_seed, b[k].noise_seed);
    EXPECT_EQ(a[k].pushes.size(), b[k].pushes.size());
    differs |= a[k].noise_seed != c[k].noise_seed;
  }
  EXPECT_TRUE(differs);
  // The first is the nominal roll-out (noise only); disturbance 0 makes all undisturbed.
  EXPECT_TRUE(a[0].pushes.empty());
  EXPECT_EQ(a[0].payload_kg, 0.0);
  EXPECT_FALSE(a[0].ground_friction.has_value());
  // The others carry at most one kind of disturbance each.
  for (int k = 1; k < 6; ++k) {
    const int kinds = !a[k].pushes.empty() + (a[k].terrain != rollout::TerrainKind::None) +
                      a[k].ground_friction.has_value() + (a[k].payload_kg > 0);
    EXPECT_LE(kinds, 1) << k;
  }
  for (const auto& sc : optimize::sample_scenarios(s, walking_trot(), 3, 7, 0.0, 0.0)) {
    EXPECT_TRUE(sc.pushes.empty());
    EXPECT_FALSE(sc.sensor_noise);
    EXPECT_EQ(sc.terrain, rollout::TerrainKind::None);
  }
  EXPECT_DOUBLE_EQ(optimize::robust_cost({1.0, 2.0, 6.0}, 0.5), 3.0 + 0.5 * 3.0);
}

// Obstacle placement drawn per roll-out when asked: within the range, varying, the same for
// the same seed; the first roll-out's other draws are those of a run without it, and
// without it every obstacle stands at the suite's place.
TEST(RobustSampling, ObstaclePlaceIsDrawnInItsRangeWhenAsked) {
  optimize::ScenarioSampling s;
  s.rollouts = 6;
  for (int g = 0; g < 4; ++g)
    for (const auto& sc : optimize::sample_scenarios(s, walking_trot(), 3, g, 1.0, 1.0))
      EXPECT_EQ(sc.place.path_share, rollout::PathPlace{}.path_share);
  const auto fixed = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  s.obstacle_share_min = 0.2;
  s.obstacle_share_max = 0.6;
  const auto drawn = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  ASSERT_EQ(drawn.size(), 6u);
  EXPECT_EQ(drawn[0].noise_seed, fixed[0].noise_seed);
  EXPECT_EQ(drawn[0].terrain, fixed[0].terrain);
  double lo = 1, hi = 0;
  for (int g = 0; g < 4; ++g)
    for (const auto& sc : optimize::sample_scenarios(s, walking_trot(), 3, g, 1.0, 1.0)) {
      EXPECT_GE(sc.place.path_share, 0.2);
      EXPECT_LE(sc.place.path_share, 0.6);
      lo = std::min(lo, sc.place.path_share);
      hi = std::max(hi, sc.place.path_share);
    }
  EXPECT_GT(hi - lo, 0.2) << "24 draws spread over the range";
  const auto again = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(again[k].place.path_share, drawn[k].place.path_share);
}

// More and higher steps up when asked: over many draws the shares come out as set, the
// heights stay in their range, and the roll-outs that stay another kind are the very
// ones drawn without the options (the sequence is kept).
TEST(RobustSampling, StepShareUpShareAndLeastHeightShapeTheSteps) {
  optimize::ScenarioSampling s;
  s.rollouts = 11;
  s.step_probability = 1.0;
  auto count = [&](const optimize::ScenarioSampling& o, int* up, int* down, double* lowest) {
    *up = *down = 0;
    *lowest = 1;
    for (int g = 0; g < 200; ++g)
      for (const auto& sc : optimize::sample_scenarios(o, walking_trot(), 3, g, 1.0, 1.0)) {
        if (sc.terrain == rollout::TerrainKind::StepUp) ++*up;
        if (sc.terrain == rollout::TerrainKind::StepDown) ++*down;
        if (sc.terrain == rollout::TerrainKind::StepUp || sc.terrain == rollout::TerrainKind::StepDown)
          *lowest = std::min(*lowest, sc.terrain_height_m);
      }
  };
  int up = 0, down = 0;
  double lowest = 0;
  count(s, &up, &down, &lowest);   // 2000 disturbed roll-outs, one in five a step
  EXPECT_NEAR(up + down, 400, 60);
  EXPECT_NEAR(up, down, 70);
  EXPECT_LT(lowest, 0.027);
  optimize::ScenarioSampling more = s;
  more.step_share = 0.6;
  more.step_up_share = 0.9;
  more.step_height_min_share = 0.9;
  count(more, &up, &down, &lowest);
  EXPECT_NEAR(up + down, 1200, 90);
  EXPECT_NEAR(up, 0.9 * (up + down), 50);
  EXPECT_GE(lowest, 0.9 * 0.05);
  for (int g = 0; g < 20; ++g) {
    const auto a = optimize::sample_scenarios(s, walking_trot(), 3, g, 1.0, 1.0);
    const auto b = optimize::sample_scenarios(more, walking_trot(), 3, g, 1.0, 1.0);
    for (int k = 0; k < 11; ++k) {
      EXPECT_EQ(a[k].noise_seed, b[k].noise_seed);
      const bool a_step = a[k].terrain == rollout::TerrainKind::StepUp || a[k].terrain == rollout::TerrainKind::StepDown;
      const bool b_step = b[k].terrain == rollout::TerrainKind::StepUp || b[k].terrain == rollout::TerrainKind::StepDown;
      EXPECT_TRUE(b_step || !a_step) << "a step stays a step";
      if (!b_step) {
        EXPECT_EQ(a[k].pushes.size(), b[k].pushes.size());
        EXPECT_EQ(a[k].payload_kg, b[k].payload_kg);
        EXPECT_EQ(a[k].terrain, b[k].terrain);
      }
    }
  }
}

// The feasibility term: a gait that shuffles, walks backwards, crouches or loses its flight
// pays per m/s, metre and flight share short, a gait that runs as commanded pays nothing.
TEST(RobustSampling, FeasibilityPenalisesShufflingAndCrouchingOnly) {
  optimize::ScenarioSampling s;
  rollout::RolloutMetrics walking;
  walking.command_speed_mps = 0.4;
  walking.mean_speed_mps = 0.38;
  walking.body_apex_per_stride_m = {0.44, 0.46};
  EXPECT_EQ(optimize::feasibility_penalty(s, walking), 0.0) << "off by default";
  s.nominal_speed_fraction = 0.8;
  s.nominal_apex_min_m = 0.40;
  s.feasibility_weight = 1000;
  EXPECT_EQ(optimize::feasibility_penalty(s, walking), 0.0);

  rollout::RolloutMetrics shuffling = walking;
  shuffling.mean_speed_mps = 0.02;
  EXPECT_NEAR(optimize::feasibility_penalty(s, shuffling), 1000 * (0.32 - 0.02), 1e-9);
  rollout::RolloutMetrics backwards = walking;
  backwards.mean_speed_mps = -0.07;
  EXPECT_NEAR(optimize::feasibility_penalty(s, backwards), 1000 * (0.32 + 0.07), 1e-9);
  rollout::RolloutMetrics crouched = walking;
  crouched.body_apex_per_stride_m = {0.30, 0.34};
  EXPECT_NEAR(optimize::feasibility_penalty(s, crouched), 1000 * (0.40 - 0.32), 1e-9);
  rollout::RolloutMetrics fell_at_once = walking;
  fell_at_once.mean_speed_mps = 0;
  fell_at_once.body_apex_per_stride_m.clear();
  EXPECT_NEAR(optimize::feasibility_penalty(s, fell_at_once), 1000 * (0.32 + 0.40), 1e-9);
  // Trotting in place has no speed to reach.
  rollout::RolloutMetrics in_place = shuffling;
  in_place.command_speed_mps = 0.0;
  EXPECT_EQ(optimize::feasibility_penalty(s, in_place), 0.0);

  // A flying trot that lands its flight pays per unit of flight share it lost.
  s.nominal_flight_min = 0.08;
  rollout::RolloutMetrics flying = walking;
  flying.flight_fraction = 0.11;
  EXPECT_EQ(optimize::feasibility_penalty(s, flying), 0.0);
  rollout::RolloutMetrics grounded = walking;
  grounded.flight_fraction = 0.01;
  EXPECT_NEAR(optimize::feasibility_penalty(s, grounded), 1000 * (0.08 - 0.01), 1e-9);

  // The robot's limits: a tenth per rad/s over the peak joint speed, a hundredth per W.
  s.nominal_flight_min = 0;
  s.nominal_joint_speed_max_radps = 10;
  s.nominal_power_max_w = 180;
  rollout::RolloutMetrics within = walking;
  within.peak_joint_speed_radps = 9.9;
  within.peak_power_w = 175;
  EXPECT_EQ(optimize::feasibility_penalty(s, within), 0.0);
  rollout::RolloutMetrics fast_joints = within;
  fast_joints.peak_joint_speed_radps = 12.5;
  EXPECT_NEAR(optimize::feasibility_penalty(s, fast_joints), 1000 * 0.1 * 2.5, 1e-9);
  rollout::RolloutMetrics hot = within;
  hot.peak_power_w = 230;
  EXPECT_NEAR(optimize::feasibility_penalty(s, hot), 1000 * 0.01 * 50, 1e-9);
}

// The nominal roll-out can run noise-free, as `pronk eval` does, so that the limits are
// checked where they are met; the other roll-outs keep their noise and their draws.
TEST(RobustSampling, TheNominalRollOutCanRunWithoutNoiseAndTheOthersDrawAsBefore) {
  optimize::ScenarioSampling s;
  s.rollouts = 5;
  const auto noisy = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  s.nominal_noise_free = 1;
  const auto clean = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  ASSERT_EQ(clean.size(), noisy.size());
  EXPECT_TRUE(noisy[0].sensor_noise);
  EXPECT_FALSE(noisy[0].noise_free);
  EXPECT_FALSE(clean[0].sensor_noise);
  EXPECT_TRUE(clean[0].noise_free);
  for (std::size_t k = 1; k < clean.size(); ++k) {
    EXPECT_TRUE(clean[k].sensor_noise) << k;
    EXPECT_FALSE(clean[k].noise_free) << k;
    EXPECT_EQ(clean[k].noise_seed, noisy[k].noise_seed) << k;
    EXPECT_EQ(clean[k].terrain, noisy[k].terrain) << k;
    EXPECT_EQ(clean[k].pushes.size(), noisy[k].pushes.size()) << k;
  }
  // Without a nominal roll-out every roll-out is disturbed and noisy, flag or not.
  s.include_nominal = 0;
  EXPECT_TRUE(optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0)[0].sensor_noise);
}

// With nominal_in_both_engines the second roll-out is nominal too, in the other engine,
// and the limits count in the engine where the gait is worse; the later draws stay.
TEST(RobustSampling, ASecondNominalRollOutRunsInTheOtherEngineAndTheWorseDecides) {
  optimize::ScenarioSampling s;
  s.rollouts = 4;
  s.cross_engine = 1;
  s.nominal_noise_free = 1;
  const auto one = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  s.nominal_in_both_engines = 1;
  EXPECT_EQ(optimize::nominal_rollouts(s), 2);
  const auto two = optimize::sample_scenarios(s, walking_trot(), 3, 7, 1.0, 1.0);
  ASSERT_EQ(two.size(), 4u);
  EXPECT_NE(two[0].engine, two[1].engine);
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(two[k].noise_free) << k;
    EXPECT_FALSE(two[k].sensor_noise) << k;
    EXPECT_TRUE(two[k].pushes.empty()) << k;
    EXPECT_EQ(two[k].terrain, rollout::TerrainKind::None) << k;
    EXPECT_FALSE(two[k].payload_kg > 0) << k;
  }
  // The sampled one drew a disturbance in this generation, so the flag changed it.
  EXPECT_TRUE(!one[1].pushes.empty() || one[1].terrain != rollout::TerrainKind::None || one[1].payload_kg > 0 ||
              one[1].ground_friction.has_value());
  for (std::size_t k = 2; k < two.size(); ++k) {
    EXPECT_EQ(two[k].noise_seed, one[k].noise_seed) << k;
    EXPECT_EQ(two[k].terrain, one[k].terrain) << k;
    EXPECT_EQ(two[k].engine, one[k].engine) << k;
  }

  s.nominal_joint_speed_max_radps = 10;
  std::vector<rollout::RolloutMetrics> m(4);
  for (auto& r : m) {
    r.command_speed_mps = 0.0;
    r.peak_joint_speed_radps = 9.0;
  }
  m[1].peak_joint_speed_radps = 13.0;   // over in the other engine only
  m[2].peak_joint_speed_radps = 30.0;   // a disturbed roll-out: not checked
  EXPECT_NEAR(optimize::feasibility_penalty(s, m), 1000 * 0.1 * 3.0, 1e-9);
  s.nominal_in_both_engines = 0;
  EXPECT_EQ(optimize::feasibility_penalty(s, m), 0.0);
  // Without cross_engine there is no other engine, so one nominal roll-out.
  s.nominal_in_both_engines = 1;
  s.cross_engine = 0;
  EXPECT_EQ(optimize::nominal_rollouts(s), 1);
}

// The GUI's Stress button watches and stops the suite through RunControl.
TEST(StressSuite, ProgressCountsEveryRollOutInOrderAndLeavesTheReportAlone) {
  const rollout::StressOptions o{1.0, 1, 2};
  const auto plain = rollout::run_stress(starleth(), walking_trot(), o);
  std::vector<std::size_t> done;
  std::size_t total = 0;
  rollout::RunControl control;
  control.progress = [&](std::size_t d, std::size_t t) {
    done.push_back(d);
    total = t;
  };
  const auto watched = rollout::run_stress(starleth(), walking_trot(), o, control);
  ASSERT_EQ(watched.entries.size(), plain.entries.size());
  EXPECT_EQ(total, plain.entries.size());
  ASSERT_EQ(done.size(), plain.entries.size());
  for (std::size_t i = 0; i < done.size(); ++i) EXPECT_EQ(done[i], i + 1);
  for (std::size_t i = 0; i < plain.entries.size(); ++i) {
    EXPECT_EQ(watched.entries[i].name, plain.entries[i].name);
    EXPECT_EQ(watched.entries[i].survived, plain.entries[i].survived) << plain.entries[i].name;
    EXPECT_EQ(watched.entries[i].mean_speed_mps, plain.entries[i].mean_speed_mps) << plain.entries[i].name;
  }
}

TEST(StressSuite, AStopEndsTheRunBetweenRollOuts) {
  std::stop_source source;
  rollout::RunControl control;
  control.stop = source.get_token();
  int calls = 0;
  control.progress = [&](std::size_t, std::size_t) {
    ++calls;
    source.request_stop();
  };
  // One thread: the stop after the first roll-out leaves none under way.
  EXPECT_THROW(rollout::run_stress(starleth(), walking_trot(), {1.0, 1, 1}, control), rollout::Cancelled);
  EXPECT_EQ(calls, 1);
}
