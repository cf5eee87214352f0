#include "preset/optimization_section.h"

#include "optimize/param_space.h"

namespace pronk::preset {

using param::FieldError;
using detail::expect;
using detail::read_number;

void read_optimization(const Json& j, Preset& p, std::vector<FieldError>& errors) {
  const std::string prefix = "optimization.";
  if (!expect(j, j.is_object(), "optimization", "an object", errors)) return;
  optimize::OptimizationSettings& o = p.optimization;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    const Json& v = it.value();
    const std::string path = prefix + key;
    if (key == "free") {
      if (!expect(v, v.is_object(), path, "an object of \"name\": [lower, upper]", errors)) continue;
      o.free.clear();
      for (auto f = v.begin(); f != v.end(); ++f) {
        const bool pair = f->is_array() && f->size() == 2 && (*f)[0].is_number() && (*f)[1].is_number();
        if (expect(*f, pair, path + "." + f.key(), "[lower, upper]", errors))
          o.free.push_back({f.key(), (*f)[0].get<double>(), (*f)[1].get<double>()});
      }
    } else if (key == "ties") {
      if (!expect(v, v.is_object(), path, "an object of \"follower\": \"leader\"", errors)) continue;
      o.ties.clear();
      for (auto t = v.begin(); t != v.end(); ++t)
        if (expect(*t, t->is_string(), path + "." + t.key(), "a parameter name", errors))
          o.ties.emplace_back(t.key(), t->get<std::string>());
    } else if (key == "weights") {
      read_fields(v, "optimization.weights.", o.weights, Fields::Optional, errors);
    } else if (key == "scenarios") {
      read_fields(v, "optimization.scenarios.", o.scenarios, Fields::Optional, errors);
      // A drawn range needs its lower end at most its upper end.
      auto ordered = [&](const char* lower, double lo, const char* upper, double hi) {
        if (lo > hi)
          errors.push_back({path + "." + lower, path + "." + lower + ": " + param::Range::format(lo) +
                                                    ", expected at most " + upper + " (" + param::Range::format(hi) + ")"});
      };
      ordered("friction_min", o.scenarios.friction_min, "friction_max", o.scenarios.friction_max);
      // A lower end given without an upper end (0: off) would be ignored: say so instead.
      ordered("obstacle_share_min", o.scenarios.obstacle_share_min, "obstacle_share_max",
              o.scenarios.obstacle_share_max);
    } else if (key == "targets") {
      read_fields(v, "optimization.targets.", o.targets, Fields::Optional, errors);
    } else if (key == "curriculum") {
      if (!expect(v, v.is_array(), path, "a list of stages", errors)) continue;
      o.curriculum.clear();
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string sp = path + "[" + std::to_string(i) + "].";
        optimize::CurriculumStage st;
        if (!expect(v[i], v[i].is_object(), path + "[" + std::to_string(i) + "]", "an object", errors)) continue;
        for (auto f = v[i].begin(); f != v[i].end(); ++f)
          if (f.key() != "noise_scale" && f.key() != "joint_range_margin_rad" && f.key() != "torque_limit_nm" &&
              f.key() != "disturbance_scale")
            errors.push_back({sp + f.key(), sp + f.key() + " is not a known field"});
        read_number(v[i], "noise_scale", sp, st.noise_scale, errors);
        read_number(v[i], "joint_range_margin_rad", sp, st.joint_range_margin_rad, errors);
        read_number(v[i], "torque_limit_nm", sp, st.torque_limit_nm, errors);
        read_number(v[i], "disturbance_scale", sp, st.disturbance_scale, errors);
        o.curriculum.push_back(st);
      }
    } else if (key == "evaluations" || key == "population") {
      if (expect(v, v.is_number_integer(), path, "a whole number", errors))
        (key == "evaluations" ? o.evaluations : o.population) = v.get<int>();
    } else if (key == "seed") {
      read_number(j, "seed", prefix, o.seed, errors);
    } else if (key == "sigma0") {
      read_number(j, "sigma0", prefix, o.sigma0, errors);
    } else if (key == "rollout_seconds") {
      read_number(j, "rollout_seconds", prefix, o.rollout_seconds, errors);
    } else if (key == "advance_success_fraction") {
      read_number(j, "advance_success_fraction", prefix, o.advance_success_fraction, errors);
    } else {
      errors.push_back({path, path + " is not a known field"});
    }
  }
}

Json write_optimization(const Preset& p) {
  const optimize::OptimizationSettings& o = p.optimization;
  Json j = Json::object();
  Json free = Json::object();
  for (const auto& f : o.free) free[f.name] = Json::array({f.lower, f.upper});
  j["free"] = free;
  Json ties = Json::object();
  for (const auto& [follower, leader] : o.ties) ties[follower] = leader;
  j["ties"] = ties;
  j["weights"] = write_fields(o.weights);
  j["targets"] = write_fields(o.targets);
  j["evaluations"] = o.evaluations;
  j["population"] = o.population;
  j["seed"] = o.seed;
  j["sigma0"] = o.sigma0;
  j["rollout_seconds"] = o.rollout_seconds;
  Json stages = Json::array();
  for (const auto& st : o.curriculum)
    stages.push_back({{"noise_scale", st.noise_scale},
                      {"joint_range_margin_rad", st.joint_range_margin_rad},
                      {"torque_limit_nm", st.torque_limit_nm},
                      {"disturbance_scale", st.disturbance_scale}});
  j["curriculum"] = stages;
  j["advance_success_fraction"] = o.advance_success_fraction;
  j["scenarios"] = write_fields(o.scenarios);
  return j;
}

void read_provenance(const Json& j, Preset& p, std::vector<FieldError>& errors) {
  if (!expect(j, j.is_object(), "provenance", "an object", errors)) return;
  optimize::Provenance v;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path = "provenance." + it.key();
    const Json& x = it.value();
    if (it.key() == "start_preset" || it.key() == "date" || it.key() == "pronk_version") {
      if (!expect(x, x.is_string(), path, "a string", errors)) continue;
      (it.key() == "start_preset" ? v.start_preset : it.key() == "date" ? v.date : v.pronk_version) = x.get<std::string>();
    } else if (it.key() == "evaluations") {
      if (expect(x, x.is_number_integer(), path, "a whole number", errors)) v.evaluations = x.get<int>();
    } else if (it.key() == "best_cost" || it.key() == "start_cost") {
      if (expect(x, x.is_number(), path, "a number", errors))
        (it.key() == "best_cost" ? v.best_cost : v.start_cost) = x.get<double>();
    } else {
      errors.push_back({path, path + " is not a known field"});
    }
  }
  p.provenance = v;
}

Json write_provenance(const Preset& p) {
  if (!p.provenance) return Json();
  const auto& v = *p.provenance;
  return {{"start_preset", v.start_preset}, {"evaluations", v.evaluations}, {"best_cost", v.best_cost},
          {"start_cost", v.start_cost},     {"date", v.date},               {"pronk_version", v.pronk_version}};
}

std::vector<FieldError> validate_optimization(const Preset& p) {
  std::vector<FieldError> errors = p.optimization.validate();
  const optimize::ParamSpace space(p.setup());
  for (const auto& f : p.optimization.free) {
    const std::string path = "optimization.free." + f.name;
    if (!space.contains(f.name)) {
      errors.push_back({path, path + " is not a parameter of the preset (names look like gait.duty_fore)"});
      continue;
    }
    const param::Range& r = space.entry(f.name).range;
    if (!r.contains(f.lower) || !r.contains(f.upper))
      errors.push_back({path, path + " has bounds [" + param::Range::format(f.lower) + ", " +
                                  param::Range::format(f.upper) + "], expected bounds within " + r.to_string()});
  }
  for (const auto& [follower, leader] : p.optimization.ties) {
    const std::string path = "optimization.ties." + follower;
    if (!space.contains(follower) || !space.contains(leader))
      errors.push_back({path, path + " ties unknown parameters (" + follower + " to " + leader + ")"});
  }
  return errors;
}

}  // namespace pronk::preset
