#include "rollout/setup.h"

#include <algorithm>
#include <cmath>

namespace pronk::rollout {

motion::Command CommandProfile::at(double gait_time_s, double cycle_s) const {
  motion::Command c;
  const double ramp_s = ramp_strides * cycle_s;
  const double a = ramp_s > 0 ? std::clamp(gait_time_s / ramp_s, 0.0, 1.0) : 1.0;
  c.forward_mps = forward_start_mps + a * (forward_end_mps - forward_start_mps);
  c.lateral_mps = lateral_mps;
  c.yaw_rate_radps = yaw_rate_radps;
  return c;
}

std::vector<param::FieldError> Setup::validate() const {
  std::vector<param::FieldError> errors = gait.validate("gait.");
  for (auto& e : motion.validate("motion.")) errors.push_back(e);
  for (auto& e : control.validate("control.")) errors.push_back(e);
  param::check_ranges(command, "command.", errors);
  param::check_ranges(simulation, "simulation.", errors);
  if (simulation.seed != std::floor(simulation.seed))
    errors.push_back({"simulation.seed", "simulation.seed is " + param::Range::format(simulation.seed) +
                                             ", expected a whole number"});
  double previous_s = 0.0;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const GaitChange& c = changes[i];
    const std::string at = "changes[" + std::to_string(i) + "].";
    for (auto& e : c.gait.validate(at + "gait.")) errors.push_back(e);
    for (auto& e : c.motion.validate(at + "motion.")) errors.push_back(e);
    for (auto& e : c.control.validate(at + "control.")) errors.push_back(e);
    param::check_ranges(c.command, at + "command.", errors);
    if (!(c.at_s >= previous_s) || !std::isfinite(c.at_s))
      errors.push_back({at + "at_s", at + "at_s is " + param::Range::format(c.at_s) + ", expected a gait time >= " +
                                         param::Range::format(previous_s) + " (changes in time order)"});
    else
      previous_s = c.at_s;
    if (!(c.strides >= 0.0 && c.strides <= kMaxTransitionStrides))
      errors.push_back({at + "strides", at + "strides is " + param::Range::format(c.strides) +
                                            ", expected a number of strides in [0, 100]"});
  }
  return errors;
}

}  // namespace pronk::rollout
