// `pronk eval --preset P [--seconds S] [--json]`: one closed-loop roll-out, headless.
// Prints whether and when it fell, distance and speed against the command, body height
// and pitch ranges, the measured footfalls of each leg against the APS pattern, flight,
// peak joint speed and power (with the robot limits a gait exceeds), the cost terms of
// eq. (3) and the real-time factor.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command/eval.h"
#include "command/engine.h"
#include "command/robot.h"
#include "commands.h"
#include "gait/classify.h"
#include "io/atomic_file.h"
#include "preset/preset.h"
#include "rollout/robot_limits.h"
#include "rollout/trace.h"

namespace pronk::app {
namespace {

struct EvalOptions {
  std::string preset;
  double seconds = 20.0;
  bool json = false;
  bool noise = false;
  std::string trace;
  std::string robot;
  std::string engine;
  std::vector<std::string> then;   // "PRESET@SECONDS"
  double blend_strides = 1.0;
};

// "--then PRESET@SECONDS[:keep|:spread]": the preset file, the gait time of the change and
// how the legs re-phase (gait::Rephase: ":spread", the default, LeastMovement; ":keep"
// KeepLf). Throws CommandError for a malformed value or a preset that does not load.
rollout::GaitChange parse_then(const std::string& arg, const preset::Preset& first, double strides) {
  const auto at = arg.rfind('@');
  if (at == std::string::npos || at == 0 || at + 1 == arg.size())
    throw command::CommandError("--then " + arg + ": expected PRESET@SECONDS[:keep|:spread] (presets/bound.json@6)");
  const std::string path = arg.substr(0, at);
  std::string time = arg.substr(at + 1);
  auto how = gait::Rephase::LeastMovement;
  if (const auto colon = time.find(':'); colon != std::string::npos) {
    const std::string mode = time.substr(colon + 1);
    if (mode != "spread" && mode != "keep")
      throw command::CommandError("--then " + arg + ": '" + mode + "' is not a way to re-phase (expected :keep, :spread or nothing)");
    how = mode == "keep" ? gait::Rephase::KeepLf : gait::Rephase::LeastMovement;
    time = time.substr(0, colon);
  }
  double t = 0.0;
  try {
    std::size_t used = 0;
    t = std::stod(time, &used);
    if (used != time.size()) throw std::invalid_argument(time);
  } catch (const std::exception&) {
    throw command::CommandError("--then " + arg + ": '" + time + "' is not a number of seconds");
  }
  preset::Preset target;
  try {
    target = preset::load(path);
  } catch (const preset::PresetError& e) {
    throw command::CommandError(std::string("--then: ") + e.what());
  }
  if (target.robot != first.robot)
    throw command::CommandError("--then " + arg + ": that preset is for robot '" +
                                (target.robot.empty() ? "starleth" : target.robot) + "', the first for '" +
                                (first.robot.empty() ? "starleth" : first.robot) + "'");
  if (!target.family.empty())
    throw command::CommandError("--then " + arg + ": that preset is an automatic gait (a family), expected a preset of one gait");
  if (!first.family.empty())
    throw command::CommandError("--then " + arg + ": the first preset is an automatic gait, which picks its gaits by speed");
  const std::string name = target.name.empty() ? std::filesystem::path(path).stem().string() : target.name;
  rollout::GaitChange change = command::gait_change_to(target, name, t, strides);
  change.rephase = how;
  return change;
}

void print_transitions(const std::vector<rollout::TransitionReport>& transitions) {
  for (const auto& t : transitions) {
    std::printf("\ntransition to %s at %.2f s, blended over %g strides%s; planned lags FL %.3f PL %.3f HL %.3f\n",
                t.to.c_str(), t.at_s, t.strides, t.rephase == gait::Rephase::KeepLf ? " keeping LF's rhythm" : "",
                t.planned[0], t.planned[1], t.planned[2]);
    if (t.settled_stride > 0)
      std::printf("           on the diagram (within %.2f cycle) from stride %d on\n", rollout::kLagTolerance,
                  t.settled_stride);
    else
      std::printf("           the lags did not settle within %.2f cycle of the diagram\n", rollout::kLagTolerance);
    std::printf("%8s %9s %8s %8s %8s %8s\n", "stride", "start [s]", "FL", "PL", "HL", "error");
    for (std::size_t k = 0; k < t.strides_after.size() && k < 8; ++k) {
      const auto& s = t.strides_after[k];
      std::printf("%8zu %9.2f %8.3f %8.3f %8.3f %8.3f\n", k + 1, s.start_s, s.lags[0], s.lags[1], s.lags[2],
                  s.worst_error);
    }
  }
}

void print_text(const std::string& source, const model::RobotModel& robot, const preset::Preset& p, const rollout::RolloutMetrics& m,
                const optimize::CostBreakdown& cost, const std::vector<std::string>& limits,
                const std::vector<std::string>& gaits_seen) {
  if (p.family.empty()) {
    std::printf("preset     %s (%s)\n", source.c_str(), std::string(gait::class_name(gait::classify(p.gait))).c_str());
  } else {
    std::string members;
    for (const auto& m : p.family.members)
      members += (members.empty() ? "" : ", ") + m.name + " " + std::to_string(m.speed_mps).substr(0, 4) + " m/s";
    std::printf("preset     %s (automatic gait: %s)\n", source.c_str(), members.c_str());
  }
  if (p.description.find("simulation only") != std::string::npos)
    std::printf("note       simulation only: %s\n", p.description.c_str());
  if (m.fell)
    std::printf("result     FELL after %.2f s: %s\n", m.fall_time_s, m.fall_reason.c_str());
  else
    std::printf("result     ran %.1f s without falling\n", m.seconds);
  std::printf("distance   %.2f m, mean forward speed %.3f m/s (command %.3f m/s)\n", m.distance_m,
              m.mean_speed_mps, m.command_speed_mps);
  if (m.steady_speed_mps != 0.0 || m.steady_command_mps != 0.0)
    std::printf("steady     %.3f m/s after the ramp (command %.3f m/s)\n", m.steady_speed_mps, m.steady_command_mps);
  if (m.steady_yaw_command_radps != 0.0)
    std::printf("turning    %.3f rad/s after the ramp (command %.3f rad/s)%s\n", m.steady_yaw_rate_radps,
                m.steady_yaw_command_radps,
                m.turning_radius_m > 0 ? (", a circle of " + std::to_string(m.turning_radius_m).substr(0, 4) + " m radius").c_str()
                                       : "");
  std::printf("body       height %.3f .. %.3f m, pitch %.1f .. %.1f deg\n", m.body_height_m[0], m.body_height_m[1],
              m.pitch_rad[0] * 180 / M_PI, m.pitch_rad[1] * 180 / M_PI);
  std::printf("flight     %.1f %% of the time below the 10 N contact threshold, %.1f %% with no contact force"
              " at all (planned %.1f %%)\n",
              100 * m.flight_fraction, 100 * m.flight_fraction_zero_force, 100 * m.planned_flight_fraction);
  std::printf("hop        centre of mass %.3f m above its mean support height per stride; foot clearance %.3f m\n",
              m.hop_height_m, m.foot_clearance_m);
  std::printf("hips       %+.3f m fore, %+.3f m hind against the plan in stance (mean of measured - planned)\n",
              m.hip_height_error_m[0], m.hip_height_error_m[1]);
  std::printf("estimator  velocity error %.3f m/s RMS; at the end position drift %.3f m, height %+.3f m, heading %+.3f rad;"
              " %d foot slips gated\n",
              m.estimate_velocity_rms_mps, m.estimate_position_drift_m, m.estimate_height_error_m,
              m.estimate_heading_error_rad, m.estimator_slips);
  std::string seen;
  for (const auto& g : gaits_seen) seen += (seen.empty() ? "" : " -> ") + g;
  std::printf("gaits      %s (the classes the measured footfalls ran, in order)\n", seen.empty() ? "none measured" : seen.c_str());
  std::printf("transport  cost of transport %.3f (positive work / (m g distance))\n", m.cost_of_transport);
  // 0.2: the suite's slippery plank, about a wet floor's friction.
  std::printf("friction   needs a friction coefficient of %.3f (95 %% of the loaded feet's |F_t| / F_n)%s\n",
              m.required_friction, m.required_friction > 0.2 ? "; above 0.2 (a wet floor) its feet will slide" : "");
  std::printf("\n%-4s %12s %10s %14s %10s %8s\n", "leg", "duty factor", "(planned)", "touch-down lag", "(planned)",
              "steps");
  for (int leg = 0; leg < 4; ++leg) {
    const auto& f = m.legs[leg];
    std::printf("%-4s %12.3f %10.3f %14.3f %10.3f %8zu\n", model::kLegNames[leg], f.duty_factor,
                f.planned_duty_factor, f.touchdown_lag, f.planned_touchdown_lag, f.touchdowns_s.size());
  }
  std::printf("\npeaks      joint speed %.1f rad/s, power %.0f W, torque %.1f Nm\n", m.peak_joint_speed_radps,
              m.peak_power_w, m.peak_torque_nm);
  std::printf("clamps     %s\n", rollout::clamp_report(robot, m).c_str());
  if (limits.empty()) {
    const auto& f = robot.figures();
    std::printf("limits     within %s's limits: controller clamp %g Nm, drives %g Nm and %g rad/s, %g W, joint range\n",
                robot.name().c_str(), f.controller_clamp_nm, robot.effort_limits().maxCoeff(),
                robot.velocity_limits().maxCoeff(), f.power_limit_w);
  } else {
    for (const auto& l : limits) std::printf("limits     exceeds %s\n", l.c_str());
  }
  std::printf("cost       %.4g:", cost.total);
  for (const auto& [name, v] : cost.terms)
    if (v != 0.0) std::printf(" %s %.3g", name.c_str(), v);
  std::printf("\nspeed      %.1fx real time\n", m.real_time_factor);
}

// `--engine both`: the same roll-out in Bullet and in MuJoCo, side by side.
void print_both(const std::string& source, const rollout::RolloutMetrics& b, const rollout::RolloutMetrics& m) {
  std::printf("preset     %s: the same roll-out in both engines\n\n", source.c_str());
  std::printf("%-28s %12s %12s %12s\n", "", "bullet", "mujoco", "mujoco - bullet");
  auto row = [](const char* name, double x, double y, const char* fmt) {
    char a[32], c[32], d[32];
    std::snprintf(a, sizeof a, fmt, x);
    std::snprintf(c, sizeof c, fmt, y);
    std::snprintf(d, sizeof d, fmt, y - x);
    std::printf("%-28s %12s %12s %12s\n", name, a, c, d);
  };
  auto fell = [](const rollout::RolloutMetrics& r) {
    char buf[64];
    if (r.fell) std::snprintf(buf, sizeof buf, "fell %.2f s", r.fall_time_s);
    else std::snprintf(buf, sizeof buf, "ran %.1f s", r.seconds);
    return std::string(buf);
  };
  std::printf("%-28s %12s %12s\n", "result", fell(b).c_str(), fell(m).c_str());
  row("mean speed [m/s]", b.mean_speed_mps, m.mean_speed_mps, "%.3f");
  row("steady speed [m/s]", b.steady_speed_mps, m.steady_speed_mps, "%.3f");
  row("flight [%]", 100 * b.flight_fraction, 100 * m.flight_fraction, "%.1f");
  for (int leg = 0; leg < 4; ++leg) {
    const std::string name = std::string("duty factor ") + model::kLegNames[leg];
    row(name.c_str(), b.legs[leg].duty_factor, m.legs[leg].duty_factor, "%.3f");
  }
  for (int leg = 1; leg < 4; ++leg) {
    const std::string name = std::string("touch-down lag ") + model::kLegNames[leg];
    row(name.c_str(), b.legs[leg].touchdown_lag, m.legs[leg].touchdown_lag, "%.3f");
  }
  row("cost of transport", b.cost_of_transport, m.cost_of_transport, "%.3f");
  row("required friction", b.required_friction, m.required_friction, "%.3f");
  row("fore hips - plan [m]", b.hip_height_error_m[0], m.hip_height_error_m[0], "%+.3f");
  row("hind hips - plan [m]", b.hip_height_error_m[1], m.hip_height_error_m[1], "%+.3f");
  row("body height min [m]", b.body_height_m[0], m.body_height_m[0], "%.3f");
  row("body height max [m]", b.body_height_m[1], m.body_height_m[1], "%.3f");
  row("peak power [W]", b.peak_power_w, m.peak_power_w, "%.0f");
  row("real time factor", b.real_time_factor, m.real_time_factor, "%.0f");
}

int run_eval(const EvalOptions& opt) {
  preset::Preset p;
  try {
    p = preset::load(opt.preset);
  } catch (const preset::PresetError& e) {
    std::fprintf(stderr, "pronk eval: %s\n", e.what());
    return 1;
  }
  command::EvalRequest request{opt.seconds, opt.noise, {}, {}};
  std::optional<model::RobotModel> loaded;
  const bool both = opt.engine == "both";
  try {
    for (const auto& arg : opt.then) request.changes.push_back(parse_then(arg, p, opt.blend_strides));
    command::check_eval_request(request);
    loaded = command::load_robot_for(opt.robot, p, opt.preset);
    command::apply_engine(both ? "mujoco" : opt.engine, p);   // both: MuJoCo must be built in
    if (both && !opt.trace.empty()) throw command::CommandError("--trace takes one engine, not --engine both");
  } catch (const command::CommandError& e) {
    std::fprintf(stderr, "pronk eval: %s\n", e.what());
    return 1;
  }
  const model::RobotModel& robot = *loaded;
  rollout::TraceRecorder trace;
  if (!opt.trace.empty()) {
    try {
      io::check_writable(opt.trace);
    } catch (const io::IoError& e) {
      std::fprintf(stderr, "pronk eval: --trace: %s\n", e.what());
      return 1;
    }
    request.on_step = [&trace](const rollout::Simulation& s) { trace.record(s); };
  }
  if (both) {
    preset::Preset in_bullet = p;
    in_bullet.simulation.engine = sim::EngineKind::Bullet;
    const command::Evaluation b = command::evaluate(robot, in_bullet, request);
    const command::Evaluation m = command::evaluate(robot, p, request);
    if (opt.json) {
      nlohmann::ordered_json j;
      j["preset"] = opt.preset;
      j["bullet"] = command::eval_json(b);
      j["mujoco"] = command::eval_json(m);
      std::cout << j.dump(2) << "\n";
    } else {
      print_both(opt.preset, b.metrics, m.metrics);
    }
    return 0;
  }
  const command::Evaluation ev = command::evaluate(robot, p, request);
  if (!opt.trace.empty()) {
    try {
      trace.write(opt.trace);
    } catch (const io::IoError& e) {
      std::fprintf(stderr, "pronk eval: --trace: %s\n", e.what());
      return 1;
    }
  }
  if (opt.json)
    std::cout << command::eval_json(ev).dump(2) << "\n";
  else
  {
    print_text(opt.preset, robot, p, ev.metrics, ev.cost, ev.limits, ev.gait_classes_seen);
    print_transitions(ev.transitions);
  }
  return 0;
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto opt = std::make_shared<EvalOptions>();
  auto* cmd = app.add_subcommand("eval", "Run one closed-loop roll-out of a preset headless and report it");
  cmd->add_option("--preset", opt->preset, "Preset file (presets/*.json)")->required();
  cmd->add_option("--seconds", opt->seconds, "Seconds of gait after the settle phase (default 20)");
  cmd->add_flag("--json", opt->json, "Machine-readable output (keys in design.md)");
  cmd->add_flag("--noise", opt->noise, "Add robot-like sensor noise (0.01 rad, 0.05 rad/s, 1 cm)");
  add_robot_option(cmd, opt->robot);
  add_engine_option(cmd, opt->engine);
  cmd->add_option("--then", opt->then,
                  "Change the gait while running: PRESET@SECONDS (gait time), repeatable, in time order; "
                  "the legs re-phase with the least movement (PRESET@SECONDS:keep: LF keeps its rhythm)")
      ->take_all();
  cmd->add_option("--blend", opt->blend_strides, "Strides over which each --then change blends (default 1; 0: at once)");
  cmd->add_option("--trace", opt->trace, "Write a telemetry CSV, one row per control tick (docs/telemetry.md)");
  cmd->callback([opt] { set_exit_status(run_eval(*opt)); });
}

}  // namespace pronk::app
