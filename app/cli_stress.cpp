// `pronk stress --preset P [--json] [--threads K] [--seeds N] [--seconds S] [--severity F]`: the
// robustness suite (rollout/stress.h) on one preset: a table of the scenarios, whether
// each survived, when and why it fell, speed against the command and the lowest base
// height, and the score (scenarios survived / total).
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command/engine.h"
#include "command/robot.h"
#include "command/stress.h"
#include "commands.h"
#include "farm.h"
#include "preset/preset.h"
#include "io/atomic_file.h"
#include "rollout/stress.h"
#include "rollout/trace.h"

namespace pronk::app {
namespace {

struct StressCliOptions {
  std::string preset;
  bool json = false;
  int threads = 0;
  int seeds = 5;
  double seconds = 10.0;
  double severity = 1.0;
  std::vector<std::string> only;
  std::string trace;
  std::string robot;
  std::string engine;
};

// `workers` ("3 ranks x 2 threads") only in an MPI job.
void print_table(const std::string& preset, const rollout::StressReport& r, double seconds, const std::string& workers) {
  char severity[48] = "";
  if (r.severity != 1.0) std::snprintf(severity, sizeof severity, ", severity %g", r.severity);
  std::printf("preset   %s, %zu scenarios of %.1f s of gait%s%s\n\n", preset.c_str(), r.entries.size(), seconds,
              severity, workers.empty() ? "" : (" on " + workers).c_str());
  std::printf("%-20s %-9s %9s %10s %10s %9s  %s\n", "scenario", "result", "fell at", "speed", "command", "min z",
              "reason");
  for (const auto& e : r.entries) {
    char fell[32] = "-";
    if (e.fall_time_s >= 0) std::snprintf(fell, sizeof fell, "%.2f s", e.fall_time_s);
    std::printf("%-20s %-9s %9s %8.3f m/s %6.3f m/s %7.3f m  %s\n", e.name.c_str(), e.verdict(), fell,
                e.mean_speed_mps, e.command_speed_mps, e.min_body_height_m, e.reason().c_str());
  }
  std::printf("\nscore    %d / %zu = %.3f\n", r.survived(), r.entries.size(), r.score);
}

// One scenario's roll-out with a telemetry row per control tick, written to `path`.
int write_trace_of_scenario(const model::RobotModel& robot, const preset::Preset& p, const rollout::Scenario& sc,
                            double seconds, const std::string& path) {
  try {
    io::check_writable(path);
    rollout::TraceRecorder trace;
    rollout::run_scenario(robot, p.setup(), sc, seconds, [&trace](const rollout::Simulation& s) { trace.record(s); });
    trace.write(path);
    std::fprintf(stderr, "pronk stress: wrote %zu rows of %s to %s\n", trace.rows(), sc.name.c_str(), path.c_str());
  } catch (const io::IoError& e) {
    std::fprintf(stderr, "pronk stress: --trace: %s\n", e.what());
    return 1;
  }
  return 0;
}

int run_stress_cli(const StressCliOptions& o) {
  if (is_worker_rank()) return serve_farm("stress", o.preset, o.threads, farm_robot_dir(o.robot, o.preset));
  std::unique_ptr<parallel::Coordinator> farm;   // rank 0 of an MPI job; see cli_optimize.cpp
  try {
    farm = start_farm("stress", o.preset, o.threads, farm_robot_dir(o.robot, o.preset));
  } catch (const parallel::FarmError& e) {
    std::fprintf(stderr, "pronk stress: %s\n", e.what());
    return 1;
  }
  preset::Preset p;
  try {
    p = preset::load(o.preset);
  } catch (const preset::PresetError& e) {
    std::fprintf(stderr, "pronk stress: %s\n", e.what());
    return 1;
  }
  const rollout::StressOptions options{o.seconds, o.seeds, o.threads, o.only, farm.get(), o.severity};
  std::vector<rollout::Scenario> scenarios;
  std::optional<model::RobotModel> loaded;
  try {
    loaded = command::load_robot_for(o.robot, p, o.preset);
    command::apply_engine(o.engine, p);
    command::check_stress_options(options);
    scenarios = command::stress_scenarios(p.setup(), options, loaded->figures());
  } catch (const command::CommandError& e) {
    std::fprintf(stderr, "pronk stress: %s\n", e.what());
    return 1;
  }
  const model::RobotModel& robot = *loaded;
  if (!o.trace.empty()) {
    if (scenarios.size() != 1) {
      std::fprintf(stderr, "pronk stress: --trace needs exactly one scenario (--only NAME), got %zu\n",
                   scenarios.size());
      return 1;
    }
    if (int rc = write_trace_of_scenario(robot, p, scenarios[0], o.seconds, o.trace); rc != 0) return rc;
  }
  rollout::StressReport r;
  try {
    r = rollout::run_stress(robot, p.setup(), options);
  } catch (const parallel::FarmError& e) {
    std::fprintf(stderr, "pronk stress: %s; the suite stops unfinished\n", e.what());
    return 1;
  }
  if (o.json)
    std::cout << command::stress_json(o.preset, r).dump(2) << "\n";
  else
    print_table(o.preset, r, o.seconds, farm ? farm->describe() : "");
  return 0;
}

}  // namespace

void add_stress_command(CLI::App& app) {
  auto opt = std::make_shared<StressCliOptions>();
  auto* cmd = app.add_subcommand("stress", "Run the robustness suite on a preset (pushes, steps, plank, friction, "
                                           "payload, sensor noise, actuator delay)");
  cmd->add_option("--preset", opt->preset, "Preset file (presets/*.json)")->required();
  cmd->add_flag("--json", opt->json, "Machine-readable output");
  cmd->add_option("--threads", opt->threads, "Threads for the scenarios (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--seeds", opt->seeds, "Sensor-noise seeds, one scenario each (default 5)");
  cmd->add_option("--seconds", opt->seconds, "Seconds of gait per scenario (default 10)");
  cmd->add_option("--severity", opt->severity,
                  "Scale the suite: pushes, steps, payload, sensor noise and extra delay times S, the low and plank "
                  "frictions divided by S (default 1; 0.1-5)");
  cmd->add_option("--only", opt->only, "Run only these scenarios (names as in the table; repeat or comma-separate)")
      ->delimiter(',');
  add_robot_option(cmd, opt->robot);
  add_engine_option(cmd, opt->engine);
  cmd->add_option("--trace", opt->trace, "With one --only scenario: write its telemetry CSV (docs/telemetry.md)");
  cmd->callback([opt] { set_exit_status(run_stress_cli(*opt)); });
}

}  // namespace pronk::app
