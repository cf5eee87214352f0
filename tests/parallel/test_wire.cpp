// The bytes a farm task and its result travel as: every scalar of a setup, every field of
// a scenario and the curriculum stage's joint limits arrive bit for bit, and a result
// carries exactly what makes the cost, the history row and the stress line the same.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "optimize/cost.h"
#include "parallel/wire.h"

using namespace pronk;

namespace {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every visited scalar set to a value no default has (and not a round decimal).
rollout::Setup unusual_setup() {
  rollout::Setup s;
  s.motion.hip_height_fore_knots = {0.01, -0.02, 0.03, 0.0, 0.05, -0.06};
  s.motion.hip_height_hind_knots = {0.004, 0.005};
  int k = 0;
  s.visit([&](std::string_view, double& v, const param::Range&) { v = 0.1 + 1.0 / (3.0 + k++); });
  return s;
}

rollout::RolloutMetrics rich_metrics() {
  rollout::RolloutMetrics m;
  double v = 0.1;
  auto next = [&] { return v += 0.0123456789; };
  m.fell = true;
  m.fall_time_s = next();
  m.fall_reason = "base too low";
  m.seconds = 3.0 + next();
  m.mean_speed_mps = next();
  m.command_speed_mps = next();
  m.speed_tracking_error = next();
  m.body_height_m = {next(), next() + 0.3};
  m.flight_fraction = next();
  m.mean_stride_s = next();
  m.required_friction = 0.3 + next();   // above the cost's default bound, so its term is on
  m.hip_height_error_m = {-next(), next()};
  m.effort = {next(), next(), next(), next(), next(), next(), next(), next()};
  m.foot_apex_per_swing_m = {next(), next(), next()};
  m.body_apex_per_stride_m = {next(), next()};
  for (auto& leg : m.legs) {
    leg.duty_factor = next();
    leg.touchdown_lag = next();
    leg.planned_duty_factor = next();
    leg.planned_touchdown_lag = next();
    leg.touchdowns_s = {next(), next()};
  }
  return m;
}

template <class T, class Write, class Read>
T round_trip(const T& value, Write write, Read read) {
  parallel::WireWriter w;
  write(w, value);
  const std::string bytes = w.take();
  parallel::WireReader r(bytes);
  T out = read(r);
  EXPECT_TRUE(r.at_end());
  return out;
}

}  // namespace

TEST(Wire, EverySetupScalarArrivesBitForBit) {
  const rollout::Setup s = unusual_setup();
  const rollout::Setup back = round_trip(s, parallel::write_setup, parallel::read_setup);
  EXPECT_EQ(back, s);
  EXPECT_EQ(back.motion.hip_height_fore_knots.size(), 6u);
  // The command's speed schedule is no scalar of visit(): it travels beside them.
  rollout::Setup scheduled = s;
  scheduled.command.schedule = {{0.0, 0.1}, {3.5, 0.45}, {9.0, 0.0}};
  EXPECT_EQ(round_trip(scheduled, parallel::write_setup, parallel::read_setup), scheduled);
  // A gait family would be lost on the way: refused.
  rollout::Setup automatic = s;
  automatic.family.members.resize(2);
  parallel::WireWriter w;
  EXPECT_THROW(parallel::write_setup(w, automatic), parallel::WireError);
}

TEST(Wire, EveryScenarioFieldArrives) {
  rollout::Scenario s;
  s.name = "push_and_plank";
  s.pushes = {{3.1, 0.2, {-60.0, 1.5, 0.25}}, {4.7, 0.1, {0.0, 70.0, 0.0}}};
  s.terrain = rollout::TerrainKind::Plank;
  s.terrain_height_m = 0.013;
  s.plank_friction = 0.21;
  s.plank_depth_m = 0.37;
  s.place = {0.31, 0.29};
  s.ground_friction = 0.45;
  s.payload_kg = 2.5;
  s.payload_offset_m = {0.1, -0.06, 0.08};
  s.sensor_noise = true;
  s.noise_scale = 0.7;
  s.noise_seed = 12345;
  s.noise_free = true;
  s.extra_delay_s = 0.0025;
  s.engine = sim::EngineKind::MuJoCo;
  const rollout::Scenario b = round_trip(s, parallel::write_scenario, parallel::read_scenario);
  EXPECT_EQ(b.name, s.name);
  ASSERT_EQ(b.pushes.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(b.pushes[i].start_gait_s, s.pushes[i].start_gait_s);
    EXPECT_EQ(b.pushes[i].duration_s, s.pushes[i].duration_s);
    EXPECT_EQ(b.pushes[i].force_heading_n, s.pushes[i].force_heading_n);
  }
  EXPECT_EQ(b.terrain, s.terrain);
  EXPECT_EQ(b.terrain_height_m, s.terrain_height_m);
  EXPECT_EQ(b.plank_friction, s.plank_friction);
  EXPECT_EQ(b.plank_depth_m, s.plank_depth_m);
  EXPECT_EQ(b.place.ahead_m, s.place.ahead_m);
  EXPECT_EQ(b.place.path_share, s.place.path_share);
  EXPECT_EQ(b.ground_friction, s.ground_friction);
  EXPECT_EQ(b.payload_kg, s.payload_kg);
  EXPECT_EQ(b.payload_offset_m, s.payload_offset_m);
  EXPECT_EQ(b.sensor_noise, s.sensor_noise);
  EXPECT_EQ(b.noise_scale, s.noise_scale);
  EXPECT_EQ(b.noise_seed, s.noise_seed);
  EXPECT_EQ(b.noise_free, s.noise_free);
  EXPECT_EQ(b.extra_delay_s, s.extra_delay_s);
  EXPECT_EQ(b.engine, s.engine);
  // A field added to Scenario changes its size: add it to parallel/wire.cpp and above,
  // then update this number.
  EXPECT_EQ(sizeof(rollout::Scenario), 200u);
  // No ground friction given stays none.
  const rollout::Scenario plain = round_trip(rollout::Scenario{}, parallel::write_scenario, parallel::read_scenario);
  EXPECT_FALSE(plain.ground_friction.has_value());
}

// With every weight on, every field the cost reads moves the cost: one left behind would
// arrive at its default and change it.
TEST(Wire, AResultGivesTheSameCostBitForBit) {
  rollout::ScenarioResult res;
  res.metrics = rich_metrics();
  res.obstacle_reached = true;
  const rollout::ScenarioResult back = round_trip(res, parallel::write_result, parallel::read_result);
  optimize::CostWeights w;
  w.visit([](std::string_view, double& v, const param::Range&) { v = 1.0; });
  const optimize::CostTargets t;
  const auto a = optimize::rollout_cost(res.metrics, 4.0, w, t), b = optimize::rollout_cost(back.metrics, 4.0, w, t);
  EXPECT_TRUE(same_bits(a.total, b.total)) << a.total << " vs " << b.total;
  for (const auto& [name, v] : a.terms) EXPECT_TRUE(same_bits(v, b.terms.at(name))) << name;
  // Each term really depends on the metrics (a zero term would hide a lost field).
  for (const auto& [name, v] : a.terms) EXPECT_NE(v, optimize::rollout_cost({}, 4.0, w, t).terms.at(name)) << name;
  // What the history row and the stress table show.
  EXPECT_EQ(back.metrics.fell, res.metrics.fell);
  EXPECT_EQ(back.metrics.flight_fraction, res.metrics.flight_fraction);
  EXPECT_EQ(back.metrics.mean_speed_mps, res.metrics.mean_speed_mps);
  EXPECT_EQ(back.metrics.fall_time_s, res.metrics.fall_time_s);
  EXPECT_EQ(back.metrics.fall_reason, res.metrics.fall_reason);
  EXPECT_EQ(back.metrics.command_speed_mps, res.metrics.command_speed_mps);
  EXPECT_EQ(back.metrics.body_height_m, res.metrics.body_height_m);
  EXPECT_TRUE(back.obstacle_reached);
}

TEST(Wire, ABatchCarriesTheStageLimitsOntoTheShippedModel) {
  const model::RobotModel stage = starleth().with_limits(0.05, 15.0);
  const std::vector<rollout::Setup> setups{unusual_setup(), rollout::Setup{}};
  const std::vector<rollout::Scenario> scenarios{{.name = "nominal"}, {.name = "low", .ground_friction = 0.4}};
  parallel::WireWriter w;
  parallel::write_batch(w, {&stage, &setups, &scenarios, 2.5});
  const std::string bytes = w.take();
  parallel::WireReader r(bytes);
  const parallel::ReceivedBatch b = parallel::read_batch(r, starleth());
  EXPECT_EQ(b.model.lower_limits(), stage.lower_limits());
  EXPECT_EQ(b.model.upper_limits(), stage.upper_limits());
  EXPECT_EQ(b.model.effort_limits(), stage.effort_limits());
  EXPECT_NE(b.model.effort_limits(), starleth().effort_limits());
  EXPECT_EQ(b.setups, setups);
  ASSERT_TRUE(b.scenarios.has_value());
  EXPECT_EQ(b.scenarios->size(), 2u);
  EXPECT_EQ(b.seconds, 2.5);
  EXPECT_EQ(b.view().size(), 4u);

  // Plain roll-outs stay plain.
  parallel::WireWriter plain;
  parallel::write_batch(plain, {&stage, &setups, nullptr, 1.0});
  const std::string plain_bytes = plain.take();
  parallel::WireReader pr(plain_bytes);
  EXPECT_FALSE(parallel::read_batch(pr, starleth()).scenarios.has_value());
}

TEST(Wire, AModelThatDiffersBeyondItsLimitsOrADamagedMessageIsRefused) {
  const model::RobotModel heavier = starleth().with_payload(3.0, {0.1, 0, 0});
  const std::vector<rollout::Setup> setups{rollout::Setup{}};
  parallel::WireWriter w;
  parallel::write_batch(w, {&heavier, &setups, nullptr, 1.0});
  std::string bytes = w.take();
  {
    parallel::WireReader r(bytes);
    EXPECT_THROW(parallel::read_batch(r, starleth()), parallel::WireError);
  }
  parallel::WireWriter ok;
  parallel::write_batch(ok, {&starleth(), &setups, nullptr, 1.0});
  bytes = ok.take();
  bytes.resize(bytes.size() - 5);
  parallel::WireReader cut(bytes);
  EXPECT_THROW(parallel::read_batch(cut, starleth()), parallel::WireError);
}
