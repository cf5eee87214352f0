#pragma once
// What an optimization of a preset is (the preset's "optimization" section): which
// parameters are free within which bounds, which ones are tied, the cost weights and
// targets, the budget, the seed, the roll-out length and the curriculum.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "optimize/cost.h"
#include "optimize/robust.h"

namespace pronk::optimize {

struct FreeParam {
  std::string name;
  double lower = 0.0;
  double upper = 0.0;
  bool operator==(const FreeParam&) const = default;
};

// One stage of the curriculum (Section III): sensor noise as a share of the robot-like
// level, joint ranges narrowed by a margin, actuator torque limited. The optimizer moves
// to the next stage once a generation's share of roll-outs that did not fall reaches
// advance_success_fraction.
struct CurriculumStage {
  double noise_scale = 0.0;
  double joint_range_margin_rad = 0.0;
  double torque_limit_nm = 30.0;
  // Share of the robust scenarios' disturbances (pushes, payload, steps, friction) in
  // this stage: the paper's curriculum starts ideal and ends at the robot's reality.
  double disturbance_scale = 1.0;
  bool operator==(const CurriculumStage&) const = default;
};

// The largest roll-out budget a preset may ask for (and a checkpoint may carry).
inline constexpr int kMaxEvaluations = 10000000;

struct OptimizationSettings {
  std::vector<FreeParam> free;
  std::vector<std::pair<std::string, std::string>> ties;   // follower, leader
  CostWeights weights;
  CostTargets targets;
  int evaluations = 1000;        // roll-out budget, across restarts and stages (<= kMaxEvaluations)
  int population = 0;            // 0: 4 + floor(3 ln N), the paper's choice
  double seed = 1;               // a whole number
  double sigma0 = 0.3;           // share of each parameter's box
  double rollout_seconds = 10.0;
  std::vector<CurriculumStage> curriculum;   // empty: one ideal stage
  ScenarioSampling scenarios;                // robust cost: roll-outs per candidate and what varies
  double advance_success_fraction = 0.5;
  bool operator==(const OptimizationSettings&) const = default;

  // Problems with their paths under "optimization.".
  std::vector<param::FieldError> validate() const;
};

// Where an optimized preset came from.
struct Provenance {
  std::string start_preset;
  int evaluations = 0;
  double best_cost = 0.0;
  double start_cost = 0.0;
  std::string date;           // ISO 8601, UTC
  std::string pronk_version;
  bool operator==(const Provenance&) const = default;
};

}  // namespace pronk::optimize
