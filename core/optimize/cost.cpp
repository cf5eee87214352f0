#include "optimize/cost.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pronk::optimize {
namespace {

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Keeps a term finite whatever a diverging roll-out measured.
double finite(double x) { return std::isfinite(x) ? std::clamp(x, -1e6, 1e6) : 1e6; }

}  // namespace

CostBreakdown rollout_cost(const rollout::RolloutMetrics& m, double planned_seconds, const CostWeights& w,
                           const CostTargets& targets) {
  CostBreakdown c;
  const double T = std::max(m.seconds, 1e-3);
  const double joint_time = T * model::kNumJoints;
  auto add = [&](const char* name, double weight, double value) {
    const double v = weight == 0.0 ? 0.0 : finite(weight * value);
    c.terms[name] = v;
    c.total += v;
  };
  add("torque_squared", w.torque_squared, m.effort.torque_squared / T);
  add("positive_work", w.positive_work, m.effort.positive_work_j / T);
  add("torque_rate", w.torque_rate, m.effort.torque_rate / T);
  double apex_error = 0.0;
  for (double a : m.foot_apex_per_swing_m) apex_error += (a - targets.foot_apex_m) * (a - targets.foot_apex_m);
  // No swing at all is the trivial solution (standing) the apex term exists to avoid.
  apex_error = m.foot_apex_per_swing_m.empty() ? targets.foot_apex_m * targets.foot_apex_m
                                                : apex_error / static_cast<double>(m.foot_apex_per_swing_m.size());
  add("foot_apex", w.foot_apex, apex_error);
  add("joint_speed", w.joint_speed, m.effort.joint_speed_excess / T);
  add("peak_power", w.peak_power, m.effort.power_excess / T);
  add("torque_clamping", w.torque_clamping, m.effort.clamped_time_s / joint_time);
  add("joint_limits", w.joint_limits, m.effort.joint_limit_time_s / joint_time);
  const double lost = planned_seconds > 0 ? std::clamp(1.0 - m.seconds / planned_seconds, 0.0, 1.0) : 0.0;
  add("fall", w.fall, m.fell ? 1.0 + lost : 0.0);
  double body_apex_error = 0.0;
  for (double a : m.body_apex_per_stride_m) body_apex_error += (targets.body_apex_m - a) * (targets.body_apex_m - a);
  if (!m.body_apex_per_stride_m.empty()) body_apex_error /= static_cast<double>(m.body_apex_per_stride_m.size());
  add("body_apex", w.body_apex, body_apex_error);
  add("body_height_reward", w.body_height_reward, -mean(m.body_apex_per_stride_m));
  add("foot_height_reward", w.foot_height_reward, -mean(m.foot_apex_per_swing_m));
  add("stride_reward", w.stride_reward, -m.mean_stride_s);
  add("flight_reward", w.flight_reward, -m.flight_fraction);
  add("speed_tracking", w.speed_tracking, m.speed_tracking_error);
  double footfall_error = 0.0;
  for (const auto& f : m.legs) {
    const double d = std::abs(f.touchdown_lag - f.planned_touchdown_lag);
    const double lag_error = std::min(d, 1.0 - d);   // on the unit circle
    footfall_error += (f.duty_factor - f.planned_duty_factor) * (f.duty_factor - f.planned_duty_factor) +
                      lag_error * lag_error;
    // A leg that never touched down has no lag to compare: count it as half a cycle off.
    if (f.touchdowns_s.empty()) footfall_error += 0.25;
  }
  add("footfall", w.footfall, footfall_error);
  const double friction_excess = std::max(0.0, m.required_friction - targets.required_friction_max);
  add("required_friction", w.required_friction, friction_excess * friction_excess);
  const auto& hip = m.hip_height_error_m;
  add("hip_height_tracking", w.hip_height_tracking, hip[0] * hip[0] + hip[1] * hip[1]);
  return c;
}

}  // namespace pronk::optimize
