#pragma once
// GaitOptimizer: the direct policy search of the paper's Section III. CMA-ES proposes a
// generation of parameter vectors, each becomes a Setup through the ParamSpace, the
// Evaluator rolls them out in parallel, their costs (eq. 3) go back to CMA-ES. The
// curriculum moves from an ideal robot to noisier sensors and tighter limits as
// solutions succeed. One step() is one generation; the GUI runs step() in a background
// thread and `pronk optimize` in a loop with a progress line.
#include <nlohmann/json_fwd.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "model/robot_model.h"
#include "optimize/cmaes.h"
#include "optimize/cost.h"
#include "optimize/evaluator.h"
#include "optimize/param_space.h"
#include "optimize/settings.h"

namespace pronk::optimize {

// The terms a robust run adds to a record's cost breakdown: the robust cost's excess over
// the nominal roll-out's, and the feasibility term (optimize/robust.h).
inline constexpr const char* kRobustCostTerms[] = {"robust_over_nominal", "nominal_feasibility"};

// One roll-out of the search, as the history CSV writes it.
struct RolloutRecord {
  int evaluation = 0;   // 1-based, across the whole run
  int generation = 0;
  int stage = 0;
  CostBreakdown cost;
  bool fell = false;
  double flight_fraction = 0.0;
  double mean_speed_mps = 0.0;
  Eigen::VectorXd x;    // the free parameters (ParamSpace::free_names() order)
};

struct GenerationReport {
  int generation = 0;
  int evaluations = 0;
  int budget = 0;
  int stage = 0;
  double best_cost = 0.0;          // best so far in the current stage
  double generation_best = 0.0;
  double median_cost = 0.0;        // of this generation
  double success_fraction = 0.0;   // roll-outs of this generation that did not fall
  double sigma = 0.0;
  double evaluations_per_s = 0.0;
  double eta_s = 0.0;
  bool finished = false;
  StopReason stop = StopReason::none;
};

// A checkpoint holds two N x N matrices of ~25-byte numbers: far below this for any N a
// preset can free; a bigger file is something else.
inline constexpr std::size_t kMaxCheckpointBytes = std::size_t{256} << 20;

class GaitOptimizer {
 public:
  // Throws ParamSpaceError / CmaesError for a bad free parameter, bound or tie.
  // `runner`, if given, runs the roll-outs instead of this process's `threads` (the
  // ranks of an MPI job); it must outlive the optimizer. Results are the same.
  GaitOptimizer(const model::RobotModel& model, const rollout::Setup& start, const OptimizationSettings& settings,
                int threads, rollout::BatchRunner* runner = nullptr);

  // Evaluates the start setup once (not counted in the budget), for comparison.
  const CostBreakdown& start_cost();
  // One generation. Does nothing once finished().
  GenerationReport step();
  bool finished() const;

  const ParamSpace& space() const { return space_; }
  const OptimizationSettings& settings() const { return settings_; }
  const std::vector<RolloutRecord>& history() const { return history_; }
  const GenerationReport& last_report() const { return report_; }
  // Roll-outs counted so far, also right after restore().
  int evaluations() const { return static_cast<int>(cmaes_->evaluations()); }
  int stage() const { return stage_; }
  // The best parameters so far (of the current curriculum stage) as a full setup.
  rollout::Setup best_setup() const;
  double best_cost() const { return best_cost_; }
  bool has_best() const { return best_x_.size() > 0; }

  // The whole search state; restore() continues exactly where save() stopped (the
  // history is not included: the CSV holds it).
  nlohmann::json save() const;
  // Throws CmaesError naming the field; the optimizer is unchanged then.
  void restore(const nlohmann::json& checkpoint);
  // The same from a checkpoint file's text; `source` (the file) starts every message.
  void restore(std::string_view checkpoint_text, const std::string& source);
  // Reads the checkpoint file at `path` (at most kMaxCheckpointBytes) and restores it.
  void restore_file(const std::filesystem::path& path);

 private:
  // `s` as curriculum stage `stage` rolls it out.
  rollout::Setup stage_setup(const rollout::Setup& s, std::uint64_t evaluation, int stage) const;
  const model::RobotModel& stage_model();
  bool robust_enabled() const { return settings_.scenarios.rollouts >= 1; }

  const model::RobotModel& model_;
  rollout::Setup start_;
  OptimizationSettings settings_;
  ParamSpace space_;
  Evaluator evaluator_;
  std::unique_ptr<Cmaes> cmaes_;
  std::vector<std::unique_ptr<model::RobotModel>> stage_models_;
  int stage_ = 0;
  Eigen::VectorXd best_x_;
  double best_cost_ = 0.0;
  std::vector<RolloutRecord> history_;
  GenerationReport report_;
  CostBreakdown start_cost_;
  bool start_evaluated_ = false;
  double busy_s_ = 0.0;
};

}  // namespace pronk::optimize
