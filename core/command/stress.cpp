#include "command/stress.h"

#include <cstdio>
#include <stdexcept>

namespace pronk::command {

void check_stress_options(const rollout::StressOptions& o) {
  char buf[128];
  if (!(o.seconds >= 1.0 && o.seconds <= 600.0)) {
    std::snprintf(buf, sizeof buf, "--seconds is %g, expected a duration in [1, 600]", o.seconds);
    throw CommandError(buf);
  }
  if (o.noise_seeds < 0 || o.noise_seeds > 1000) {
    std::snprintf(buf, sizeof buf, "--seeds is %d, expected a count in [0, 1000]", o.noise_seeds);
    throw CommandError(buf);
  }
  if (!(o.severity >= rollout::kSeverityMin && o.severity <= rollout::kSeverityMax)) {
    std::snprintf(buf, sizeof buf, "--severity is %g, expected a factor in [%g, %g]", o.severity, rollout::kSeverityMin,
                  rollout::kSeverityMax);
    throw CommandError(buf);
  }
}

std::vector<rollout::Scenario> stress_scenarios(const rollout::Setup& setup, const rollout::StressOptions& options,
                                                const model::RobotFigures& figures) {
  try {
    return rollout::stress_suite(setup, options, figures);
  } catch (const std::invalid_argument& e) {
    throw CommandError(std::string("--only: ") + e.what());
  }
}

nlohmann::ordered_json stress_json(const std::string& preset, const rollout::StressReport& r) {
  using J = nlohmann::ordered_json;
  J j;
  j["preset"] = preset;
  j["severity"] = r.severity;
  j["score"] = r.score;
  j["survived"] = r.survived();
  j["total"] = r.entries.size();
  j["scenarios"] = J::array();
  for (const auto& e : r.entries) {
    J s;
    s["name"] = e.name;
    s["survived"] = e.survived;
    s["fall_time_s"] = e.fall_time_s < 0 ? J(nullptr) : J(e.fall_time_s);
    s["fall_reason"] = e.fall_reason;
    s["mean_speed_mps"] = e.mean_speed_mps;
    s["command_speed_mps"] = e.command_speed_mps;
    s["min_body_height_m"] = e.min_body_height_m;
    if (e.has_obstacle) s["obstacle_reached"] = e.obstacle_reached;
    if (e.missed_obstacle) s["missed_obstacle"] = true;
    j["scenarios"].push_back(s);
  }
  return j;
}

}  // namespace pronk::command
