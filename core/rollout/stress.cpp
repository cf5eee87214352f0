#include "rollout/stress.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pronk::rollout {
namespace {

constexpr double kPushDurationS = 0.2;
constexpr double kPushAfterS = 3.0;

// "5" for 5.0, "3.5" for 3.5: sizes in scenario names.
std::string size_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::round(x * 1000.0) / 1000.0);
  return buf;
}

}  // namespace

std::vector<Scenario> stress_suite(const Setup& setup, const StressOptions& o, const model::RobotFigures& robot) {
  if (!(o.severity >= kSeverityMin && o.severity <= kSeverityMax))
    throw std::invalid_argument("the severity " + size_text(o.severity) + " is outside [" + size_text(kSeverityMin) +
                                ", " + size_text(kSeverityMax) + "]");
  const double k = o.severity;
  model::RobotFigures fig = robot;
  fig.push_force_n *= k;
  fig.step_height_m *= k;
  fig.payload_kg *= k;
  const double kPushForceN = fig.push_force_n;
  std::vector<Scenario> out;
  out.push_back({.name = "nominal"});
  const double T = setup.gait.cycle_fore_s;
  const double first_stride = std::ceil(kPushAfterS / T) * T;
  const struct {
    const char* name;
    Eigen::Vector3d force;
  } directions[] = {{"front", {-kPushForceN, 0, 0}},
                    {"back", {kPushForceN, 0, 0}},
                    {"left", {0, -kPushForceN, 0}},
                    {"right", {0, kPushForceN, 0}}};
  const struct {
    const char* name;
    double phase;
  } phases[] = {{"early", 0.2}, {"late", 0.7}};
  for (const auto& d : directions)
    for (const auto& ph : phases) {
      Scenario s;
      s.name = std::string("push_") + d.name + "_" + ph.name;
      s.pushes.push_back({first_stride + ph.phase * T, kPushDurationS, d.force});
      out.push_back(s);
    }
  const std::string step = size_text(100.0 * fig.step_height_m) + "cm";
  out.push_back({.name = "step_up_" + step, .terrain = TerrainKind::StepUp, .terrain_height_m = fig.step_height_m});
  out.push_back({.name = "step_down_" + step, .terrain = TerrainKind::StepDown, .terrain_height_m = fig.step_height_m});
  out.push_back({.name = "slippery_plank", .terrain = TerrainKind::Plank, .terrain_height_m = 0.01,
                 .plank_friction = 0.2 / k, .plank_depth_m = 0.4});
  out.push_back({.name = "low_friction_" + size_text(0.4 / k), .ground_friction = 0.4 / k});
  out.push_back({.name = "payload_" + size_text(fig.payload_kg) + "kg", .payload_kg = fig.payload_kg,
                 .payload_offset_m = fig.payload_offset_m});
  for (int seed = 1; seed <= o.noise_seeds; ++seed)
    out.push_back({.name = "noise_seed_" + std::to_string(seed), .sensor_noise = true, .noise_scale = k,
                   .noise_seed = static_cast<double>(seed)});
  out.push_back({.name = "extra_delay_" + size_text(k) + "_tick", .extra_delay_s = k / setup.control.control_rate_hz});
  if (o.only.empty()) return out;
  // A harder suite's sized scenarios keep answering to their names at severity 1 too
  // (`--only step_up_5cm --severity 2` runs step_up_10cm): same order, same count.
  std::vector<std::string> plain_names;
  if (k != 1.0) {
    StressOptions plain = o;
    plain.only.clear();
    plain.severity = 1.0;
    for (const auto& sc : stress_suite(setup, plain, robot)) plain_names.push_back(sc.name);
  }
  std::vector<Scenario> chosen;
  for (const auto& name : o.only) {
    auto it = std::find_if(out.begin(), out.end(), [&](const Scenario& sc) {
      return sc.name == name || (!plain_names.empty() && plain_names[&sc - out.data()] == name);
    });
    if (it == out.end()) {
      std::string names;
      for (const auto& sc : out) names += (names.empty() ? "" : ", ") + sc.name;
      throw std::invalid_argument("no stress scenario is named '" + name + "'; the suite has " + names);
    }
    chosen.push_back(*it);
  }
  return chosen;
}

std::vector<ScenarioResult> run_scenarios(const model::RobotModel& model, const std::vector<Setup>& setups,
                                          const std::vector<Scenario>& scenarios, double seconds, int threads,
                                          const RunControl& control) {
  return run_batch_locally({&model, &setups, &scenarios, seconds}, threads, control);
}

int StressReport::survived() const {
  int n = 0;
  for (const auto& e : entries) n += e.survived;
  return n;
}

StressReport run_stress(const model::RobotModel& model, const Setup& setup, const StressOptions& o,
                        const RunControl& control) {
  const auto scenarios = stress_suite(setup, o, model.figures());
  const std::vector<Setup> setups{setup};
  const RolloutBatch batch{&model, &setups, &scenarios, o.seconds};
  const auto results = o.runner ? o.runner->run(batch, control) : run_batch_locally(batch, o.threads, control);
  StressReport r;
  r.severity = o.severity;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const auto& m = results[i].metrics;
    StressEntry e;
    e.name = scenarios[i].name;
    e.fall_time_s = m.fell ? m.fall_time_s : -1.0;
    e.fall_reason = m.fall_reason;
    e.mean_speed_mps = m.mean_speed_mps;
    e.command_speed_mps = m.command_speed_mps;
    e.min_body_height_m = m.body_height_m[0];
    e.has_obstacle = scenarios[i].terrain != TerrainKind::None;
    e.obstacle_reached = results[i].obstacle_reached;
    e.missed_obstacle = !m.fell && e.has_obstacle && !e.obstacle_reached && m.command_speed_mps >= kMovingCommandMps;
    if (e.missed_obstacle) e.fall_reason = "never reached the obstacle it was commanded to";
    e.survived = !m.fell && !e.missed_obstacle;
    r.entries.push_back(e);
  }
  r.score = r.entries.empty() ? 0.0 : static_cast<double>(r.survived()) / static_cast<double>(r.entries.size());
  return r;
}

}  // namespace pronk::rollout
