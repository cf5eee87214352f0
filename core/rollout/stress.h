#pragma once
// The robustness suite of `pronk stress` (and the GUI's Stress button): a fixed, named
// set of scenarios every shipped gait must survive. Each is a roll-out of `seconds` of
// gait after settling:
//   nominal
//   push_{front,back,left,right}_{early,late}: 60 N on the trunk for 0.2 s, in the first
//       stride after 3 s of gait, at 20 % (early) and 70 % (late) of the fore cycle
//   step_up_5cm, step_down_5cm: an unperceived 5 cm step across the path
//   slippery_plank: a plank 1 cm high, 0.4 m deep, friction 0.2, across the path
//   low_friction_0.4: ground friction 0.4 everywhere
//   payload_3kg: 3 kg on the trunk, 0.10 m ahead, 0.06 m left and 0.08 m above its origin
//   noise_seed_1 .. noise_seed_N: robot-like sensor noise, one roll-out per seed
//   extra_delay_1_tick: one control tick (2.5 ms at 400 Hz) more actuator delay
// Obstacles stand on the commanded path (rollout::PathPlace): a gait commanded to stand
// still trots in front of them, and the result says it did not reach them.
// Scenarios run in parallel; results are stored by index, so they do not depend on the
// number of threads.
#include <cstddef>
#include <string>
#include <vector>

#include "rollout/batch.h"
#include "rollout/scenario.h"

namespace pronk::rollout {

struct StressOptions {
  double seconds = 10.0;
  int noise_seeds = 5;
  int threads = 0;          // <= 0: as many as the machine has
  // Names of the scenarios to run (empty: all); an unknown name throws
  // std::invalid_argument listing the suite's names.
  std::vector<std::string> only;
  // Where the roll-outs run: null, this process's `threads`; else that runner (the ranks
  // of an MPI job), with the same results.
  BatchRunner* runner = nullptr;
  // How hard the suite is, to find a gait's margin beyond the sizes it was tuned for:
  // the pushes, steps, payload, sensor noise and extra delay are multiplied by it, the
  // low and plank frictions divided by it. 1 is the suite above; it lies in
  // [kSeverityMin, kSeverityMax].
  double severity = 1.0;
};

inline constexpr double kSeverityMin = 0.1, kSeverityMax = 5.0;

// The suite's scenarios, in order, after StressOptions::only. The pushes, steps and payload
// are the robot's (model::RobotFigures: StarlETH's 60 N, 5 cm, 3 kg by default), times the
// severity; the names of the sized ones say their size ("step_up_5cm", "payload_3kg",
// "low_friction_0.4", "extra_delay_1_tick"; at severity 2 "step_up_10cm", ...,
// "low_friction_0.2", "extra_delay_2_tick"). StressOptions::only takes either name.
std::vector<Scenario> stress_suite(const Setup& setup, const StressOptions& options,
                                   const model::RobotFigures& figures = {});

// A gait commanded forward at least this fast that never reaches a scenario's obstacle has
// not been tested by it: the scenario counts as failed ("missed"), not survived. (A gait in
// place, commanded slower, is never going to reach it, and passes as before.)
inline constexpr double kMovingCommandMps = 0.05;

struct StressEntry {
  std::string name;
  bool survived = false;            // no fall, and the obstacle reached if it was commanded there
  bool missed_obstacle = false;     // no fall, but commanded forward it never reached the obstacle
  double fall_time_s = -1.0;
  std::string fall_reason;
  double mean_speed_mps = 0.0;
  double command_speed_mps = 0.0;
  double min_body_height_m = 0.0;
  bool has_obstacle = false;
  bool obstacle_reached = false;

  // What a table shows: "survived", "MISSED" or "FELL", and why (a gait in place that
  // survived without reaching the obstacle says so).
  const char* verdict() const { return survived ? "survived" : (missed_obstacle ? "MISSED" : "FELL"); }
  std::string reason() const {
    return fall_reason.empty() && has_obstacle && !obstacle_reached ? "(did not reach the obstacle)" : fall_reason;
  }
};

struct StressReport {
  std::vector<StressEntry> entries;
  double severity = 1.0;    // StressOptions::severity
  double score = 0.0;       // survived / total
  int survived() const;
};

StressReport run_stress(const model::RobotModel& model, const Setup& setup, const StressOptions& options,
                        const RunControl& control = {});

// Every setup under every scenario, all in parallel on `threads` threads (<= 0: all):
// result[i * scenarios.size() + k] is setup i under scenario k. A setup the controller
// rejects counts as a fall at t = 0 (rejected_setup_metrics). The stress suite and the
// optimizer's robust cost both run their roll-outs here.
std::vector<ScenarioResult> run_scenarios(const model::RobotModel& model, const std::vector<Setup>& setups,
                                          const std::vector<Scenario>& scenarios, double seconds, int threads,
                                          const RunControl& control = {});

}  // namespace pronk::rollout
