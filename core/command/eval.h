#pragma once
// `pronk eval`: one roll-out of a preset and its report. The CLI prints it as text or as
// the --json document (docs/design.md, "Machine-readable output"); the Python module
// returns the same document as a dict.
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "command/error.h"
#include "model/robot_model.h"
#include "optimize/cost.h"
#include "preset/preset.h"
#include "rollout/metrics.h"
#include "rollout/transition_report.h"

namespace pronk::command {

struct EvalRequest {
  double seconds = 20.0;   // of gait after the settle phase
  bool noise = false;      // robot-like sensor noise (SensorNoise::robot_like)
  // Called after every physics step (the trace); may be empty.
  std::function<void(const rollout::Simulation&)> on_step;
  // Gait transitions during the roll-out (`--then`), in time order.
  std::vector<rollout::GaitChange> changes;
};

// A change to `target`'s gait, motion, control and command at gait time `at_s`, blended
// over `strides` fore cycles (rollout::GaitChange).
rollout::GaitChange gait_change_to(const preset::Preset& target, const std::string& name, double at_s, double strides);

// Throws CommandError ("--seconds is 0, expected a duration in (0, 3600]").
void check_eval_request(const EvalRequest& request);

struct Evaluation {
  rollout::RolloutMetrics metrics;
  optimize::CostBreakdown cost;        // the preset's own objective (what pronk optimize minimised)
  std::vector<std::string> limits;     // the robot limits the roll-out exceeded
  bool simulation_only = false;        // the preset says it needs more than the robot has
  std::vector<rollout::TransitionReport> transitions;   // one per change of the request
  // The gait classes the measured footfalls passed through, in order (rollout/gait_classes.h).
  std::vector<std::string> gait_classes_seen;
};

// Checks the request, then rolls the preset out.
Evaluation evaluate(const model::RobotModel& robot, const preset::Preset& preset, const EvalRequest& request);

// The `pronk eval --json` document.
nlohmann::ordered_json eval_json(const Evaluation& e);

}  // namespace pronk::command
