#include "optimize/settings.h"

#include <cmath>

namespace pronk::optimize {

std::vector<param::FieldError> OptimizationSettings::validate() const {
  std::vector<param::FieldError> e;
  auto bad = [&](const std::string& path, const std::string& what) { e.push_back({path, path + " " + what}); };
  for (std::size_t i = 0; i < free.size(); ++i) {
    const auto& f = free[i];
    const std::string path = "optimization.free." + f.name;
    if (!std::isfinite(f.lower) || !std::isfinite(f.upper) || !(f.lower < f.upper))
      bad(path, "has bounds [" + param::Range::format(f.lower) + ", " + param::Range::format(f.upper) +
                    "], expected finite lower < upper");
  }
  if (evaluations < 1 || evaluations > kMaxEvaluations)
    bad("optimization.evaluations", "must be in [1, " + std::to_string(kMaxEvaluations) + "]");
  if (population != 0 && population < 2) bad("optimization.population", "must be 0 (automatic) or >= 2");
  if (scenarios.cross_engine >= 0.5 && !sim::mujoco_available())
    bad("optimization.scenarios.cross_engine", "is 1, but this build has no MuJoCo (install libmujoco-dev and rebuild)");
  if (scenarios.nominal_in_both_engines >= 0.5 &&
      (scenarios.cross_engine < 0.5 || scenarios.include_nominal < 0.5 || std::lround(scenarios.rollouts) < 2))
    bad("optimization.scenarios.nominal_in_both_engines",
        "is 1, expected cross_engine 1, include_nominal 1 and rollouts >= 2 with it (its second nominal roll-out runs in "
        "the other engine)");
  if (!(seed >= 0) || seed != std::floor(seed) || seed > 9007199254740992.0)
    bad("optimization.seed", "is " + param::Range::format(seed) + ", expected a whole number >= 0");
  if (!(sigma0 > 0 && sigma0 <= 1)) bad("optimization.sigma0", "is " + param::Range::format(sigma0) + ", expected a value in (0, 1]");
  if (!(rollout_seconds > 0 && rollout_seconds <= 600))
    bad("optimization.rollout_seconds", "is " + param::Range::format(rollout_seconds) + ", expected a value in (0, 600]");
  if (!(advance_success_fraction >= 0 && advance_success_fraction <= 1))
    bad("optimization.advance_success_fraction", "expected a value in [0, 1]");
  param::check_ranges(weights, "optimization.weights.", e);
  param::check_ranges(targets, "optimization.targets.", e);
  param::check_ranges(scenarios, "optimization.scenarios.", e);
  for (std::size_t i = 0; i < curriculum.size(); ++i) {
    const auto& s = curriculum[i];
    const std::string path = "optimization.curriculum[" + std::to_string(i) + "]";
    if (!(s.noise_scale >= 0 && s.noise_scale <= 10)) bad(path + ".noise_scale", "expected a value in [0, 10]");
    if (!(s.joint_range_margin_rad >= 0 && s.joint_range_margin_rad <= 0.5))
      bad(path + ".joint_range_margin_rad", "expected a value in [0, 0.5]");
    if (!(s.torque_limit_nm > 0 && s.torque_limit_nm <= 1000))
      bad(path + ".torque_limit_nm", "expected a value in (0, 1000]");
  }
  return e;
}

}  // namespace pronk::optimize
