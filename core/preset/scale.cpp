// Dynamic similarity between two robots: the factors, and a preset scaled by them.
#include "preset/scale.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace pronk::preset {
namespace {

using model::Mat3;
using model::Vec3;

bool starts(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }
bool ends(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
bool has(std::string_view s, std::string_view part) { return s.find(part) != std::string_view::npos; }

// HAA to foot with the knee at its straightest allowed angle: how tall the robot can stand.
double usable_leg_length(const model::RobotModel& m) {
  const auto& leg = m.leg(0);
  const auto& knee = leg.joints[2];
  const double straightest = std::clamp(0.0, knee.lower_rad, knee.upper_rad);
  const double l1 = leg.segment_lengths_m[1], l2 = leg.segment_lengths_m[2];
  return leg.segment_lengths_m[0] + std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(straightest));
}

Mat3 point_inertia(double mass, const Vec3& d) { return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()); }

// The whole robot about its CoM, legs straight down (all joints at 0), per axis.
Vec3 body_inertia(const model::RobotModel& m) {
  const model::JointVector q = model::JointVector::Zero();
  const Vec3 c = m.com(q);
  Mat3 I = m.base().inertia + point_inertia(m.base().mass_kg, m.base().com - c);
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const auto frames = m.leg_frames(leg, model::LegJoints::Zero());
    for (int k = 0; k < model::kJointsPerLeg; ++k) {
      const auto& link = m.leg(leg).links[k];
      const Mat3 R = frames[k].linear();
      I += R * link.inertia * R.transpose() + point_inertia(link.mass_kg, frames[k] * link.com - c);
    }
  }
  return I.diagonal();
}

// One leg's links about its HFE joint's axis, stretched: what the swing PD gains move.
double leg_inertia(const model::RobotModel& m) {
  const auto frames = m.leg_frames(0, model::LegJoints::Zero());
  const Vec3 hfe = frames[1].translation();
  double I = 0;
  for (int k = 1; k < model::kJointsPerLeg; ++k) {
    const auto& link = m.leg(0).links[k];
    const Vec3 d = frames[k] * link.com - hfe;
    I += link.inertia(1, 1) + link.mass_kg * (d.x() * d.x() + d.z() * d.z());
  }
  return I;
}

int axis_of(std::string_view name) {
  if (ends(name, "_roll")) return 0;
  if (ends(name, "_pitch")) return 1;
  if (ends(name, "_yaw")) return 2;
  return -1;
}

}  // namespace

double RobotScales::time() const { return std::sqrt(length); }
double RobotScales::torque() const { return mass * length; }

RobotScales robot_scales(const model::RobotModel& from, const model::RobotModel& to) {
  RobotScales s;
  s.length = usable_leg_length(to) / usable_leg_length(from);
  s.mass = to.total_mass() / from.total_mass();
  s.body_inertia = body_inertia(to).cwiseQuotient(body_inertia(from));
  s.leg_inertia = leg_inertia(to) / leg_inertia(from);
  s.clamp = to.figures().controller_clamp_nm / from.figures().controller_clamp_nm;
  s.effort = to.effort_limits().maxCoeff() / from.effort_limits().maxCoeff();
  return s;
}

double scale_factor(std::string_view n, const RobotScales& s) {
  const double L = s.length, M = s.mass, T = s.time(), V = L / T;
  const double force = M, torque = s.torque(), power = torque / T, work = M * L;
  // Gains keep the loop's frequency in the robot's time units and its damping ratio:
  // stiffness ~ inertia / T^2, damping ~ inertia / T.
  if (starts(n, "control.vmc.")) {
    if (n == "control.vmc.integral_band_m") return L;
    if (n == "control.vmc.integral_band_rad") return 1.0;
    const int axis = axis_of(n);
    const double inertia = axis >= 0 ? s.body_inertia[axis] : M;
    if (has(n, ".kp_")) return inertia / (T * T);
    if (has(n, ".ki_")) return inertia / (T * T * T);   // kp over an integral time
    return inertia / T;   // kd, kff
  }
  if (starts(n, "control.legs.kp_")) return s.leg_inertia / (T * T);
  if (starts(n, "control.legs.kd_")) return s.leg_inertia / T;
  if (n == "control.legs.stance_torque_limit_nm") return s.clamp;
  // The QP weighs torque errors [Nm] against force errors [N]: keep their balance.
  if (starts(n, "control.force.s_torque_")) return 1.0 / (L * L);
  if (n == "control.force.min_normal_force_n") return force;
  if (n == "control.contact.search_step_m" || n == "control.contact.search_depth_max_m") return L;
  if (n == "control.contact.slip_speed_mps") return V;
  // The sensors are the robot's own hardware: only the contact threshold is a force.
  if (n == "simulation.sensor.contact_force_n") return force;
  if (starts(n, "simulation.")) return 1.0;
  if (starts(n, "gait.cycle_")) return T;
  if (starts(n, "gait.")) return 1.0;
  if (starts(n, "command.")) return ends(n, "_mps") ? V : ends(n, "_radps") ? 1.0 / T : 1.0;
  if (starts(n, "motion.")) return ends(n, "_m") || has(n, "_knots[") ? L : 1.0;
  // The optimizer's cost: each term's value keeps its size in the other robot's units.
  if (starts(n, "optimization.weights.")) {
    const std::string_view w = n.substr(std::string_view("optimization.weights.").size());
    if (w == "torque_squared") return 1.0 / (torque * torque);
    if (w == "positive_work") return T / work;
    if (w == "torque_rate") return 1.0 / torque;
    if (w == "foot_apex" || w == "body_apex") return 1.0 / (L * L);
    if (w == "joint_speed") return T * T;
    if (w == "peak_power") return 1.0 / (power * power);
    if (w == "body_height_reward" || w == "foot_height_reward") return 1.0 / L;
    if (w == "stride_reward") return 1.0 / T;
    if (w == "speed_tracking") return 1.0 / (V * V);
    return 1.0;
  }
  if (starts(n, "optimization.targets.")) return L;
  if (starts(n, "optimization.scenarios.")) {
    if (ends(n, "_n")) return force;
    if (ends(n, "_kg")) return M;
    if (ends(n, "_m")) return L;
    if (ends(n, "_s")) return T;
    if (n == "optimization.scenarios.feasibility_weight") return 1.0 / L;   // per m/s and per m
    return 1.0;
  }
  return 1.0;
}

Preset scale_to_robot(const Preset& p, const model::RobotModel& from, const model::RobotModel& to) {
  const RobotScales s = robot_scales(from, to);
  Preset out = p;
  auto scaled = [&](std::string_view name, double value, const param::Range& r) {
    double v = value * scale_factor(name, s);
    if (r.contains(v)) return v;
    // Inside the range, never on an open end.
    const double span = std::isfinite(r.upper - r.lower) ? r.upper - r.lower : 1.0;
    return std::clamp(v, r.lower + (r.lower_open ? 1e-6 * span : 0.0), r.upper - (r.upper_open ? 1e-6 * span : 0.0));
  };
  std::map<std::string, param::Range, std::less<>> ranges;
  out.visit([&](std::string_view name, double& v, const param::Range& r) {
    v = scaled(name, v, r);
    ranges.emplace(std::string(name), r);
  });

  optimize::OptimizationSettings& o = out.optimization;
  o.weights.visit([&](std::string_view name, double& v, const param::Range& r) {
    v = scaled("optimization.weights." + std::string(name), v, r);
  });
  o.targets.visit([&](std::string_view name, double& v, const param::Range& r) {
    v = scaled("optimization.targets." + std::string(name), v, r);
  });
  o.scenarios.visit([&](std::string_view name, double& v, const param::Range& r) {
    v = scaled("optimization.scenarios." + std::string(name), v, r);
  });
  for (auto& f : o.free) {
    const double k = scale_factor(f.name, s);
    const auto it = ranges.find(f.name);
    const param::Range r = it == ranges.end() ? param::Range{} : it->second;
    f.lower = std::clamp(f.lower * k, r.lower, r.upper);
    f.upper = std::clamp(f.upper * k, r.lower, r.upper);
  }
  for (auto& stage : o.curriculum)
    stage.torque_limit_nm *= s.effort;
  return out;
}

}  // namespace pronk::preset
