#pragma once
// `pronk stress`: the robustness suite's option checks and its --json document
// (docs/design.md); the suite itself is rollout/stress.h.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "command/error.h"
#include "rollout/stress.h"

namespace pronk::command {

// Throws CommandError for seconds outside [1, 600], seeds outside [0, 1000] or a severity
// outside [0.1, 5].
void check_stress_options(const rollout::StressOptions& options);

// The suite's scenarios after options.only; throws CommandError ("--only: ...") for an
// unknown name.
std::vector<rollout::Scenario> stress_scenarios(const rollout::Setup& setup, const rollout::StressOptions& options,
                                                const model::RobotFigures& figures);

// The `pronk stress --json` document; `preset` is the name the user gave.
nlohmann::ordered_json stress_json(const std::string& preset, const rollout::StressReport& r);

}  // namespace pronk::command
