#include "command/eval.h"

#include <cmath>
#include <cstdio>

#include "rollout/gait_classes.h"
#include "rollout/robot_limits.h"

namespace pronk::command {

void check_eval_request(const EvalRequest& request) {
  if (!(request.seconds > 0) || request.seconds > 3600) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "--seconds is %g, expected a duration in (0, 3600]", request.seconds);
    throw CommandError(buf);
  }
  double previous = 0.0;
  for (const auto& c : request.changes) {
    if (!(c.at_s >= previous) || c.at_s >= request.seconds) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "--then %s@%g: expected a gait time in [%g, %g) after the previous change",
                    c.name.c_str(), c.at_s, previous, request.seconds);
      throw CommandError(buf);
    }
    if (!(c.strides >= 0.0 && c.strides <= rollout::kMaxTransitionStrides)) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "--blend is %g, expected a number of strides in [0, %g]", c.strides,
                    rollout::kMaxTransitionStrides);
      throw CommandError(buf);
    }
    previous = c.at_s;
  }
}

rollout::GaitChange gait_change_to(const preset::Preset& target, const std::string& name, double at_s, double strides) {
  rollout::GaitChange c;
  c.at_s = at_s;
  c.strides = strides;
  c.name = name;
  c.gait = target.gait;
  c.motion = target.motion;
  c.control = target.control;
  c.command = target.command;
  return c;
}

Evaluation evaluate(const model::RobotModel& robot, const preset::Preset& preset, const EvalRequest& request) {
  check_eval_request(request);
  rollout::Setup setup = preset.setup();
  if (request.noise) setup.simulation.sensor = rollout::SensorNoise::robot_like();
  setup.changes = request.changes;
  const rollout::RolloutOptions options{request.seconds, true, request.on_step};
  Evaluation e;
  e.metrics = rollout::run_rollout(robot, setup, options).metrics;
  const auto& o = preset.optimization;
  e.cost = optimize::rollout_cost(e.metrics, request.seconds, o.weights, o.targets);
  e.limits = rollout::exceeded_limits(robot, e.metrics);
  e.simulation_only = preset.description.find("simulation only") != std::string::npos;
  e.transitions = rollout::transition_reports(setup, e.metrics);
  e.gait_classes_seen = rollout::gait_classes_seen(e.metrics);
  return e;
}

nlohmann::ordered_json eval_json(const Evaluation& e) {
  const rollout::RolloutMetrics& m = e.metrics;
  using J = nlohmann::ordered_json;
  J j;
  j["fell"] = m.fell;
  j["fall_time_s"] = m.fell ? J(m.fall_time_s) : J(nullptr);
  j["fall_reason"] = m.fall_reason;
  j["seconds"] = m.seconds;
  j["distance_m"] = m.distance_m;
  j["mean_speed_mps"] = m.mean_speed_mps;
  j["command_speed_mps"] = m.command_speed_mps;
  j["steady_speed_mps"] = m.steady_speed_mps;
  j["steady_command_mps"] = m.steady_command_mps;
  j["steady_yaw_rate_radps"] = m.steady_yaw_rate_radps;
  j["steady_yaw_command_radps"] = m.steady_yaw_command_radps;
  j["turning_radius_m"] = m.turning_radius_m > 0 ? J(m.turning_radius_m) : J(nullptr);
  j["body_height_m"] = {m.body_height_m[0], m.body_height_m[1]};
  j["pitch_rad"] = {m.pitch_rad[0], m.pitch_rad[1]};
  j["roll_rad"] = {m.roll_rad[0], m.roll_rad[1]};
  j["flight_fraction"] = m.flight_fraction;
  j["flight_fraction_zero_force"] = m.flight_fraction_zero_force;
  j["planned_flight_fraction"] = m.planned_flight_fraction;
  j["hop_height_m"] = m.hop_height_m;
  j["foot_clearance_m"] = m.foot_clearance_m;
  j["cost_of_transport"] = m.cost_of_transport;
  j["required_friction"] = m.required_friction;
  j["hip_height_error_m"] = {m.hip_height_error_m[0], m.hip_height_error_m[1]};
  j["estimator"] = {{"velocity_rms_mps", m.estimate_velocity_rms_mps},
                    {"position_drift_m", m.estimate_position_drift_m},
                    {"height_error_m", m.estimate_height_error_m},
                    {"heading_error_rad", m.estimate_heading_error_rad},
                    {"slips", m.estimator_slips}};
  j["legs"] = J::object();
  for (int leg = 0; leg < 4; ++leg) {
    const auto& f = m.legs[leg];
    j["legs"][model::kLegNames[leg]] = {{"duty_factor", f.duty_factor},
                                        {"touchdown_lag", f.touchdown_lag},
                                        {"planned_duty_factor", f.planned_duty_factor},
                                        {"planned_touchdown_lag", f.planned_touchdown_lag},
                                        {"touchdowns_s", f.touchdowns_s},
                                        {"liftoffs_s", f.liftoffs_s}};
  }
  j["peak_joint_speed_radps"] = m.peak_joint_speed_radps;
  j["peak_power_w"] = m.peak_power_w;
  j["peak_torque_nm"] = m.peak_torque_nm;
  j["controller_clamp_joint_s"] = m.effort.clamped_time_s;
  j["hardware_limit_joint_s"] = m.effort.hardware_limited_time_s;
  j["mean_stride_s"] = m.mean_stride_s;
  j["gait_classes_seen"] = e.gait_classes_seen;
  j["limits_exceeded"] = e.limits;
  j["cost"] = {{"total", e.cost.total}, {"terms", e.cost.terms}};
  j["real_time_factor"] = m.real_time_factor;
  // A gait that needs more than the robot has (the paper's pace and gallop) says so.
  j["simulation_only"] = e.simulation_only;
  if (!e.transitions.empty()) {
    // NaN (a leg that did not step) is null in JSON.
    auto number = [](double v) { return std::isfinite(v) ? J(v) : J(nullptr); };
    J list = J::array();
    for (const auto& t : e.transitions) {
      J strides = J::array();
      for (const auto& s : t.strides_after)
        strides.push_back({{"start_s", s.start_s},
                           {"lags", {number(s.lags[0]), number(s.lags[1]), number(s.lags[2])}},
                           {"worst_error", number(s.worst_error)}});
      list.push_back({{"to", t.to},
                      {"at_s", t.at_s},
                      {"blend_strides", t.strides},
                      {"rephase", t.rephase == gait::Rephase::LeastMovement ? "spread" : "keep_lf"},
                      {"planned_lags", {t.planned[0], t.planned[1], t.planned[2]}},
                      {"settled_stride", t.settled_stride >= 0 ? J(t.settled_stride) : J(nullptr)},
                      {"strides", strides}});
    }
    j["transitions"] = list;
  }
  return j;
}

}  // namespace pronk::command
