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

namespace pronk::command {

struct EvalRequest {
  double seconds = 20.0;   // of gait after the settle phase
  bool noise = false;      // robot-like sensor noise (SensorNoise::robot_like)
  // Called after every physics step (the trace); may be empty.
  std::function<void(const rollout::Simulation&)> on_step;
};

// Throws CommandError ("--seconds is 0, expected a duration in (0, 3600]").
void check_eval_request(const EvalRequest& request);

struct Evaluation {
  rollout::RolloutMetrics metrics;
  optimize::CostBreakdown cost;        // the preset's own objective (what pronk optimize minimised)
  std::vector<std::string> limits;     // the robot limits the roll-out exceeded
  bool simulation_only = false;        // the preset says it needs more than the robot has
};

// Checks the request, then rolls the preset out.
Evaluation evaluate(const model::RobotModel& robot, const preset::Preset& preset, const EvalRequest& request);

// The `pronk eval --json` document.
nlohmann::ordered_json eval_json(const Evaluation& e);

}  // namespace pronk::command
