#pragma once
// `pronk optimize`: the run's settings from the start preset and the options, and the
// best preset it writes at the end. The generation loop (GaitOptimizer::step) and its
// outputs (progress lines, history, checkpoints, a Python callback) are the caller's.
#include <string>
#include <vector>

#include "command/error.h"
#include "optimize/gait_optimizer.h"
#include "preset/preset.h"

namespace pronk::command {

struct OptimizeRequest {
  std::vector<std::string> free;   // "NAME" or "NAME=LOWER,UPPER"; empty: the preset's set
  int evals = 0;                   // 0: the preset's budget
  long long seed = -1;             // < 0: the preset's seed
  double seconds = 0;              // 0: the preset's roll-out length
};

// The preset's optimization section with the request's changes, validated. Throws
// CommandError with the CLI's message; `preset_name` is the name the user gave.
optimize::OptimizationSettings optimize_settings(const preset::Preset& start, const std::string& preset_name,
                                                 const OptimizeRequest& request);

// The preset an optimization writes: `start` with the optimizer's best setup, the run's
// settings and its provenance.
preset::Preset best_preset(const preset::Preset& start, const std::string& preset_name,
                           const optimize::OptimizationSettings& settings, const optimize::GaitOptimizer& optimizer,
                           double start_cost, const std::string& pronk_version);

// Now, as ISO 8601 UTC ("2026-12-17T08:42:20Z").
std::string iso_date_utc();

}  // namespace pronk::command
