#include "rollout/setup.h"

#include <algorithm>
#include <cmath>

namespace pronk::rollout {

motion::Command CommandProfile::at(double gait_time_s, double cycle_s) const {
  motion::Command c;
  if (!schedule.empty()) {
    const auto next = std::upper_bound(schedule.begin(), schedule.end(), gait_time_s,
                                       [](double t, const SpeedKnot& k) { return t < k.t_s; });
    if (next == schedule.begin()) c.forward_mps = schedule.front().forward_mps;
    else if (next == schedule.end()) c.forward_mps = schedule.back().forward_mps;
    else {
      const SpeedKnot& a = *(next - 1);
      const double s = (gait_time_s - a.t_s) / (next->t_s - a.t_s);
      c.forward_mps = a.forward_mps + s * (next->forward_mps - a.forward_mps);
    }
  } else {
    const double ramp_s = ramp_strides * cycle_s;
    const double a = ramp_s > 0 ? std::clamp(gait_time_s / ramp_s, 0.0, 1.0) : 1.0;
    c.forward_mps = forward_start_mps + a * (forward_end_mps - forward_start_mps);
  }
  c.lateral_mps = lateral_mps;
  c.yaw_rate_radps = yaw_rate_radps;
  return c;
}

double CommandProfile::ramp_end_s(double cycle_s) const {
  return schedule.empty() ? ramp_strides * cycle_s : schedule.back().t_s;
}

double CommandProfile::distance_m(double seconds, double cycle_s) const {
  if (schedule.empty()) {
    const double ramp_s = std::min(seconds, ramp_strides * cycle_s);
    // (Within a ramp cut short, the mean of its end speeds: the stress suite's obstacles
    // stand where this put them.)
    const double during = ramp_s * 0.5 * (forward_start_mps + forward_end_mps);
    return during + std::max(0.0, seconds - ramp_s) * forward_end_mps;
  }
  // Trapezoids between the knots (and the held ends) up to `seconds`.
  double d = 0.0, t = 0.0;
  std::vector<double> times = {0.0};
  for (const SpeedKnot& k : schedule)
    if (k.t_s > 0.0 && k.t_s < seconds) times.push_back(k.t_s);
  times.push_back(seconds);
  for (std::size_t i = 1; i < times.size(); ++i) {
    d += 0.5 * (at(t, cycle_s).forward_mps + at(times[i], cycle_s).forward_mps) * (times[i] - t);
    t = times[i];
  }
  return d;
}

void CommandProfile::check_schedule(const std::string& prefix, std::vector<param::FieldError>& errors) const {
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const std::string at = prefix + "schedule[" + std::to_string(i) + "]";
    const SpeedKnot& k = schedule[i];
    const double earliest = i == 0 ? 0.0 : schedule[i - 1].t_s;
    if (!std::isfinite(k.t_s) || (i == 0 ? k.t_s < earliest : k.t_s <= earliest))
      errors.push_back({at, at + " is at " + param::Range::format(k.t_s) + " s, expected a gait time " +
                                (i == 0 ? std::string(">= 0") : "after " + param::Range::format(earliest) + " s") +
                                " (knots in time order)"});
    if (!(std::abs(k.forward_mps) <= kMaxForwardSpeedMps))
      errors.push_back({at, at + " asks for " + param::Range::format(k.forward_mps) + " m/s, expected a forward speed in [" +
                                param::Range::format(-kMaxForwardSpeedMps) + ", " +
                                param::Range::format(kMaxForwardSpeedMps) + "]"});
  }
}

std::vector<param::FieldError> Setup::validate() const {
  std::vector<param::FieldError> errors = gait.validate("gait.");
  for (auto& e : motion.validate("motion.")) errors.push_back(e);
  for (auto& e : control.validate("control.")) errors.push_back(e);
  param::check_ranges(command, "command.", errors);
  command.check_schedule("command.", errors);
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
                                            ", expected a number of strides in [0, " +
                                            param::Range::format(kMaxTransitionStrides) + "]"});
  }
  for (auto& e : family.validate()) errors.push_back(e);
  if (!family.empty() && !changes.empty())
    errors.push_back({"changes", "changes: a roll-out with a gait family picks its gaits by speed, expected no gait "
                                 "changes with it"});
  return errors;
}

}  // namespace pronk::rollout
