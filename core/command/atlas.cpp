#include "command/atlas.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "command/eval.h"
#include "command/optimize.h"
#include "rollout/stress.h"

namespace pronk::command {

const std::vector<AtlasGait>& atlas_gaits() {
  // The classes, each from the shipped preset of that class; the hand-made walking
  // trot and the nominally optimized bound and pronk take the robust search of their start
  // presets.
  static const std::vector<AtlasGait> gaits = {
      {"static_walk", "static_walk.json", ""},
      {"trot", "walking_trot.json", "start/fast_trot_robust_start.json"},
      {"flying_trot", "flying_trot.json", ""},
      {"pace", "pace.json", ""},
      {"bound", "bound.json", "start/bound_start.json"},
      {"pronk", "pronk.json", "start/pronk_start.json"},
      {"gallop", "transverse_gallop.json", ""},
  };
  return gaits;
}

preset::Preset atlas_start(const AtlasGait& gait, const std::filesystem::path& presets_dir) {
  preset::Preset p = preset::load(presets_dir / gait.preset);
  if (!gait.search.empty()) p.optimization = preset::load(presets_dir / gait.search).optimization;
  return p;
}

std::vector<double> parse_speeds(const std::string& text) {
  auto number = [&text](const std::string& s) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() || !std::isfinite(v))
      throw CommandError("--speeds " + text + ": '" + s + "' is not a number (expected FROM:TO:STEP or A,B,C in m/s)");
    return v;
  };
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    const auto a = text.find(':'), b = text.find(':', a + 1);
    if (b == std::string::npos) throw CommandError("--speeds " + text + ": expected FROM:TO:STEP (0.1:2.0:0.1)");
    const double from = number(text.substr(0, a)), to = number(text.substr(a + 1, b - a - 1)),
                 step = number(text.substr(b + 1));
    if (!(step > 0) || !(to >= from) || (to - from) / step > 1000)
      throw CommandError("--speeds " + text + ": expected FROM <= TO and a STEP > 0 giving at most 1000 speeds");
    for (int i = 0; from + i * step <= to + 1e-9; ++i) out.push_back(std::round((from + i * step) * 1e6) / 1e6);
  } else {
    std::size_t start = 0;
    while (start <= text.size()) {
      const auto comma = text.find(',', start);
      out.push_back(number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!(out[i] > 0.0 && out[i] <= 3.0) || (i > 0 && !(out[i] > out[i - 1])))
      throw CommandError("--speeds " + text + ": expected rising speeds in (0, 3] m/s");
  return out;
}

void check_atlas_request(const AtlasRequest& r) {
  for (const auto& g : r.gaits) {
    bool known = false;
    std::string names;
    for (const auto& a : atlas_gaits()) {
      known |= a.name == g;
      names += (names.empty() ? "" : ", ") + a.name;
    }
    if (!known) throw CommandError("--gaits: '" + g + "' is not a gait of the atlas (" + names + ")");
  }
  if (r.speeds.empty()) throw CommandError("--speeds: no speeds");
  if (r.evals < 24 || r.evals > 100000)
    throw CommandError("--evals is " + std::to_string(r.evals) + ", expected 24 to 100000 roll-outs per cell (two generations at the least)");
  if (!(r.work_weight >= 0.0 && r.work_weight <= 10.0))
    throw CommandError("--work-weight: expected a weight in [0, 10] per J and second");
}

std::string cell_stem(const std::string& gait, double speed_mps) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%.2f", gait.c_str(), speed_mps);
  return buf;
}

bool atlas_sweep_ended(const std::vector<AtlasCell>& slower) {
  if (slower.size() < std::size_t(kAtlasFallsToEnd)) return false;
  for (std::size_t i = slower.size() - kAtlasFallsToEnd; i < slower.size(); ++i)
    if (slower[i].runs) return false;
  return true;
}

AtlasCell skipped_cell(const std::string& gait, double speed_mps) {
  AtlasCell c;
  c.gait = gait;
  c.speed_mps = speed_mps;
  c.skipped = true;
  return c;
}

AtlasCell run_atlas_cell(const model::RobotModel& robot, const preset::Preset& start_in, const std::string& gait,
                         double speed_mps, const AtlasRequest& request, const std::filesystem::path& preset_path,
                         const std::function<void(int, int)>& on_generation) {
  const auto wall_start = std::chrono::steady_clock::now();
  preset::Preset start = start_in;
  start.command.forward_start_mps = 0.0;
  start.command.forward_end_mps = speed_mps;
  start.command.schedule.clear();
  start.name = cell_stem(gait, speed_mps);
  OptimizeRequest opt_request;
  opt_request.evals = request.evals;
  optimize::OptimizationSettings settings = optimize_settings(start, start.name, opt_request);
  // At a fixed speed and duration the positive work is the cost of transport times m g d.
  settings.weights.positive_work = request.work_weight;
  optimize::GaitOptimizer optimizer(robot, start.setup(), settings, request.threads);
  const double start_cost = optimizer.start_cost().total;
  while (!optimizer.finished()) {
    const optimize::GenerationReport r = optimizer.step();
    if (on_generation) on_generation(r.evaluations, r.budget);
  }
  preset::Preset best = best_preset(start, start.name, settings, optimizer, start_cost, request.pronk_version);
  best.description = "pronk atlas: the " + gait + " optimized for " + std::to_string(speed_mps).substr(0, 4) +
                     " m/s (robust cost, positive work weighted " + std::to_string(request.work_weight).substr(0, 5) + ")";
  preset::save(best, preset_path);

  AtlasCell cell;
  cell.gait = gait;
  cell.speed_mps = speed_mps;
  cell.rollouts = optimizer.evaluations();
  EvalRequest eval;
  eval.seconds = 20.0;
  const Evaluation e = evaluate(robot, best, eval);
  const auto& m = e.metrics;
  cell.runs = !m.fell;
  cell.steady_speed_mps = m.steady_speed_mps;
  cell.feasible = cell.runs && std::abs(m.steady_speed_mps - speed_mps) <= 0.1 * speed_mps;
  cell.within_limits = cell.feasible && e.limits.empty();
  cell.cost_of_transport = m.cost_of_transport;
  cell.peak_power_w = m.peak_power_w;
  if (request.stress && cell.runs) {
    rollout::StressOptions so;
    so.threads = request.threads;
    cell.stress_score = rollout::run_stress(robot, best.setup(), so).score;
  }
  cell.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return cell;
}

nlohmann::ordered_json atlas_family(const std::vector<AtlasCell>& cells, double min_stress,
                                    const std::filesystem::path& atlas_dir, const std::filesystem::path& family_path) {
  std::map<double, const AtlasCell*> best;   // by speed, rising
  for (const AtlasCell& c : cells) {
    const bool robust = c.stress_score ? *c.stress_score >= min_stress : min_stress <= 0.0;
    if (!c.within_limits || !robust || c.preset.empty()) continue;   // within_limits: feasible as well
    const auto it = best.find(c.speed_mps);
    if (it == best.end() || c.cost_of_transport < it->second->cost_of_transport) best[c.speed_mps] = &c;
  }
  if (best.size() < 2) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "--family: %zu speed%s a feasible cell within the limits with a stress score of at least %.2f; "
                  "a family needs two",
                  best.size(), best.size() == 1 ? " has" : "s have", min_stress);
    throw CommandError(buf);
  }
  namespace fs = std::filesystem;
  const fs::path family_dir = fs::absolute(family_path).parent_path();
  nlohmann::ordered_json members = nlohmann::ordered_json::array();
  std::string names;
  double top = 0.0;
  for (const auto& [speed, c] : best) {
    const fs::path preset = fs::absolute(atlas_dir / c->preset).lexically_normal();
    members.push_back({{"preset", preset.lexically_relative(family_dir).generic_string()}, {"speed_mps", speed}});
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%s %.1f", names.empty() ? "" : ", ", c->gait.c_str(), speed);
    names += buf;
    top = std::max(top, speed);
  }
  char description[256];
  std::snprintf(description, sizeof description,
                "pronk atlas: the cheapest feasible gait within the limits at each speed, stress score at least %.2f; the command "
                "ramps 0 -> %.1f m/s -> 0 over 40 s: ",
                min_stress, top);
  return {{"schema", 1},
          {"name", family_path.stem().string()},
          {"description", std::string(description) + names},
          {"command", {{"gait", "auto"}, {"schedule", {{0, 0.0}, {20, top}, {40, 0.0}}}}},
          {"family", {{"blend_strides", 1}, {"hysteresis", 0.1}, {"members", members}}}};
}

nlohmann::ordered_json cell_json(const AtlasCell& c) {
  using J = nlohmann::ordered_json;
  return {{"gait", c.gait},
          {"speed_mps", c.speed_mps},
          {"feasible", c.feasible},
          {"runs", c.runs},
          {"within_limits", c.within_limits},
          {"steady_speed_mps", c.steady_speed_mps},
          {"cost_of_transport", c.cost_of_transport},
          {"peak_power_w", c.peak_power_w},
          {"stress_score", c.stress_score ? J(*c.stress_score) : J(nullptr)},
          {"preset", c.preset},
          {"rollouts", c.rollouts},
          {"wall_s", c.wall_s},
          {"skipped", c.skipped}};
}

AtlasCell cell_from_json(const nlohmann::json& j, const std::string& source) {
  AtlasCell c;
  try {
    c.gait = j.at("gait").get<std::string>();
    c.speed_mps = j.at("speed_mps").get<double>();
    c.feasible = j.at("feasible").get<bool>();
    c.runs = j.at("runs").get<bool>();
    c.within_limits = j.at("within_limits").get<bool>();
    c.steady_speed_mps = j.at("steady_speed_mps").get<double>();
    c.cost_of_transport = j.at("cost_of_transport").get<double>();
    c.peak_power_w = j.at("peak_power_w").get<double>();
    if (!j.at("stress_score").is_null()) c.stress_score = j.at("stress_score").get<double>();
    c.preset = j.at("preset").get<std::string>();
    c.rollouts = j.at("rollouts").get<int>();
    c.wall_s = j.at("wall_s").get<double>();
    c.skipped = j.value("skipped", false);   // cells of the first atlas runs have no such key
  } catch (const nlohmann::json::exception& e) {
    throw CommandError(source + ": not an atlas cell (" + std::string(e.what()) + ")");
  }
  return c;
}

nlohmann::ordered_json atlas_json(const std::vector<AtlasCell>& cells) {
  // The cheapest feasible gait at each speed.
  std::map<double, std::size_t> cheapest;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (!cells[i].feasible) continue;
    const auto it = cheapest.find(cells[i].speed_mps);
    if (it == cheapest.end() || cells[i].cost_of_transport < cells[it->second].cost_of_transport)
      cheapest[cells[i].speed_mps] = i;
  }
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    auto j = cell_json(cells[i]);
    const auto it = cheapest.find(cells[i].speed_mps);
    j["cheapest"] = it != cheapest.end() && it->second == i;
    list.push_back(j);
  }
  return {{"cells", list}};
}

}  // namespace pronk::command
