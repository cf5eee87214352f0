#include "parallel/wire.h"

#include <cstring>

#include "motion/motion_params.h"

namespace pronk::parallel {

// A setup is its visit() scalars, the list the preset file and the optimizer share; only
// the knot counts (which set how many scalars there are) go first.
void write_setup(WireWriter& w, const rollout::Setup& s) {
  w.u64(s.motion.hip_height_fore_knots.size());
  w.u64(s.motion.hip_height_hind_knots.size());
  w.u64(static_cast<std::uint64_t>(s.simulation.engine));   // not among the scalars
  // Nor is the command's speed schedule. Gait changes and families are whole parameter
  // sets the optimizer never varies: a farm batch has none, and must not lose one.
  if (!s.changes.empty() || !s.family.empty())
    throw WireError("a setup with gait changes or a gait family does not go to the farm");
  w.u64(s.command.schedule.size());
  for (const auto& k : s.command.schedule) {
    w.f64(k.t_s);
    w.f64(k.forward_mps);
  }
  std::vector<double> values;
  s.visit([&](std::string_view, const auto& v, const param::Range&) { values.push_back(v); });
  w.f64s(values);
}

namespace {
// A speed schedule is a handful of knots; a damaged count must not allocate gigabytes.
constexpr std::uint64_t kMaxScheduleKnots = 100000;
}  // namespace

rollout::Setup read_setup(WireReader& r) {
  rollout::Setup s;
  const std::uint64_t fore = r.u64(), hind = r.u64();
  if (fore > motion::kMaxKnots || hind > motion::kMaxKnots) throw WireError("a farm message holds a damaged setup");
  s.motion.hip_height_fore_knots.assign(fore, 0.0);
  s.motion.hip_height_hind_knots.assign(hind, 0.0);
  const std::uint64_t engine = r.u64();
  if (engine > static_cast<std::uint64_t>(sim::EngineKind::MuJoCo)) throw WireError("a farm message holds a damaged setup");
  s.simulation.engine = static_cast<sim::EngineKind>(engine);
  const std::uint64_t knots = r.u64();
  if (knots > kMaxScheduleKnots) throw WireError("a farm message holds a damaged setup");
  for (std::uint64_t i = 0; i < knots && !r.at_end(); ++i) {
    const double t = r.f64();
    s.command.schedule.push_back({t, r.f64()});
  }
  const std::vector<double> values = r.f64s();
  std::size_t i = 0;
  s.visit([&](std::string_view, auto& v, const param::Range&) {
    if (i < values.size()) v = values[i];
    ++i;
  });
  if (i != values.size())
    throw WireError("a farm message's setup has " + std::to_string(values.size()) + " numbers, this build's " +
                    std::to_string(i));
  return s;
}

namespace {

void write_vec3(WireWriter& w, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) w.f64(v[k]);
}

Eigen::Vector3d read_vec3(WireReader& r) {
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = r.f64();
  return v;
}

void write_joints(WireWriter& w, const model::JointVector& v) {
  for (int k = 0; k < model::kNumJoints; ++k) w.f64(v[k]);
}

model::JointVector read_joints(WireReader& r) {
  model::JointVector v;
  for (int k = 0; k < model::kNumJoints; ++k) v[k] = r.f64();
  return v;
}

}  // namespace

// Field by field: a field added to Scenario must be added here too (test_wire checks
// every field of a scenario that sets them all).
void write_scenario(WireWriter& w, const rollout::Scenario& s) {
  w.text(s.name);
  w.u64(s.pushes.size());
  for (const auto& p : s.pushes) {
    w.f64(p.start_gait_s);
    w.f64(p.duration_s);
    write_vec3(w, p.force_heading_n);
  }
  w.u64(static_cast<std::uint64_t>(s.terrain));
  w.f64(s.terrain_height_m);
  w.f64(s.plank_friction);
  w.f64(s.plank_depth_m);
  w.f64(s.place.ahead_m);
  w.f64(s.place.path_share);
  w.u64(s.ground_friction.has_value());
  w.f64(s.ground_friction.value_or(0.0));
  w.f64(s.payload_kg);
  write_vec3(w, s.payload_offset_m);
  w.u64(s.sensor_noise);
  w.f64(s.noise_scale);
  w.f64(s.noise_seed);
  w.u64(s.noise_free);
  w.f64(s.extra_delay_s);
  w.u64(s.engine ? 1 + static_cast<std::uint64_t>(*s.engine) : 0);
}

rollout::Scenario read_scenario(WireReader& r) {
  rollout::Scenario s;
  s.name = r.text();
  const std::uint64_t pushes = r.u64();
  if (pushes > 1000000) throw WireError("a farm message holds a damaged scenario");
  for (std::uint64_t i = 0; i < pushes; ++i) {
    rollout::Push p;
    p.start_gait_s = r.f64();
    p.duration_s = r.f64();
    p.force_heading_n = read_vec3(r);
    s.pushes.push_back(p);
  }
  const std::uint64_t terrain = r.u64();
  if (terrain > static_cast<std::uint64_t>(rollout::TerrainKind::Plank)) throw WireError("a farm message holds an unknown terrain");
  s.terrain = static_cast<rollout::TerrainKind>(terrain);
  s.terrain_height_m = r.f64();
  s.plank_friction = r.f64();
  s.plank_depth_m = r.f64();
  s.place.ahead_m = r.f64();
  s.place.path_share = r.f64();
  const bool has_friction = r.u64() != 0;
  const double friction = r.f64();
  if (has_friction) s.ground_friction = friction;
  s.payload_kg = r.f64();
  s.payload_offset_m = read_vec3(r);
  s.sensor_noise = r.u64() != 0;
  s.noise_scale = r.f64();
  s.noise_seed = r.f64();
  s.noise_free = r.u64() != 0;
  s.extra_delay_s = r.f64();
  const std::uint64_t engine = r.u64();
  if (engine > 1 + static_cast<std::uint64_t>(sim::EngineKind::MuJoCo)) throw WireError("a farm message holds an unknown engine");
  if (engine > 0) s.engine = static_cast<sim::EngineKind>(engine - 1);
  return s;
}

void write_result(WireWriter& w, const rollout::ScenarioResult& res) {
  const rollout::RolloutMetrics& m = res.metrics;
  w.u64(m.fell);
  w.f64(m.fall_time_s);
  w.text(m.fall_reason);
  w.f64(m.seconds);
  w.f64(m.mean_speed_mps);
  w.f64(m.command_speed_mps);
  w.f64(m.speed_tracking_error);
  w.f64(m.body_height_m[0]);
  w.f64(m.body_height_m[1]);
  w.f64(m.flight_fraction);
  w.f64(m.mean_stride_s);
  w.f64(m.required_friction);
  w.f64(m.hip_height_error_m[0]);
  w.f64(m.hip_height_error_m[1]);
  const rollout::EffortIntegrals& e = m.effort;
  for (double v : {e.torque_squared, e.positive_work_j, e.torque_rate, e.joint_speed_excess, e.power_excess,
                   e.clamped_time_s, e.joint_limit_time_s})
    w.f64(v);
  w.f64s(m.foot_apex_per_swing_m);
  w.f64s(m.body_apex_per_stride_m);
  for (const auto& leg : m.legs) {
    w.f64(leg.duty_factor);
    w.f64(leg.touchdown_lag);
    w.f64(leg.planned_duty_factor);
    w.f64(leg.planned_touchdown_lag);
    w.f64s(leg.touchdowns_s);
  }
  w.u64(res.obstacle_reached);
}

rollout::ScenarioResult read_result(WireReader& r) {
  rollout::ScenarioResult res;
  rollout::RolloutMetrics& m = res.metrics;
  m.fell = r.u64() != 0;
  m.fall_time_s = r.f64();
  m.fall_reason = r.text();
  m.seconds = r.f64();
  m.mean_speed_mps = r.f64();
  m.command_speed_mps = r.f64();
  m.speed_tracking_error = r.f64();
  m.body_height_m[0] = r.f64();
  m.body_height_m[1] = r.f64();
  m.flight_fraction = r.f64();
  m.mean_stride_s = r.f64();
  m.required_friction = r.f64();
  m.hip_height_error_m[0] = r.f64();
  m.hip_height_error_m[1] = r.f64();
  rollout::EffortIntegrals& e = m.effort;
  for (double* v : {&e.torque_squared, &e.positive_work_j, &e.torque_rate, &e.joint_speed_excess, &e.power_excess,
                    &e.clamped_time_s, &e.joint_limit_time_s})
    *v = r.f64();
  m.foot_apex_per_swing_m = r.f64s();
  m.body_apex_per_stride_m = r.f64s();
  for (auto& leg : m.legs) {
    leg.duty_factor = r.f64();
    leg.touchdown_lag = r.f64();
    leg.planned_duty_factor = r.f64();
    leg.planned_touchdown_lag = r.f64();
    leg.touchdowns_s = r.f64s();
  }
  res.obstacle_reached = r.u64() != 0;
  return res;
}

void write_batch(WireWriter& w, const rollout::RolloutBatch& b) {
  const model::RobotModel& m = *b.model;
  write_joints(w, m.lower_limits());
  write_joints(w, m.upper_limits());
  write_joints(w, m.effort_limits());
  write_joints(w, m.velocity_limits());
  // Lets the worker check that only the limits differ from its own model file (a
  // payload, say, would not travel).
  w.f64(m.total_mass());
  w.u64(b.setups->size());
  for (const auto& s : *b.setups) write_setup(w, s);
  w.u64(b.scenarios != nullptr);
  if (b.scenarios) {
    w.u64(b.scenarios->size());
    for (const auto& s : *b.scenarios) write_scenario(w, s);
  }
  w.f64(b.seconds);
}

ReceivedBatch read_batch(WireReader& r, const model::RobotModel& shipped) {
  const auto lower = read_joints(r), upper = read_joints(r), effort = read_joints(r), velocity = read_joints(r);
  ReceivedBatch b(shipped.with_joint_limits(lower, upper, effort, velocity));
  if (r.f64() != b.model.total_mass())
    throw WireError("a batch's robot model differs from this rank's beyond its joint limits (a payload?); "
                    "the farm runs the shipped model only");
  const std::uint64_t setups = r.u64();
  for (std::uint64_t i = 0; i < setups && !r.at_end(); ++i) b.setups.push_back(read_setup(r));
  if (b.setups.size() != setups) throw WireError("a farm message ended early");
  if (r.u64() != 0) {
    const std::uint64_t k = r.u64();
    b.scenarios.emplace();
    for (std::uint64_t i = 0; i < k && !r.at_end(); ++i) b.scenarios->push_back(read_scenario(r));
    if (b.scenarios->size() != k) throw WireError("a farm message ended early");
  }
  b.seconds = r.f64();
  return b;
}

}  // namespace pronk::parallel
