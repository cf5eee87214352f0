#include "optimize/gait_optimizer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace pronk::optimize {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

ParamSpace make_space(const rollout::Setup& start, const OptimizationSettings& s) {
  if (auto errors = s.validate(); !errors.empty()) throw ParamSpaceError(param::join_messages(errors));
  ParamSpace space(start);
  for (const auto& [follower, leader] : s.ties) space.tie(follower, leader);
  for (const auto& f : s.free) space.set_free(f.name, f.lower, f.upper);
  if (space.free_names().empty()) throw ParamSpaceError("optimization.free names no parameter to optimize");
  return space;
}

}  // namespace

GaitOptimizer::GaitOptimizer(const model::RobotModel& model, const rollout::Setup& start,
                             const OptimizationSettings& settings, int threads, rollout::BatchRunner* runner)
    : model_(model), start_(start), settings_(settings), space_(make_space(start, settings)),
      evaluator_(threads, runner) {
  CmaesOptions o;
  o.population = settings.population;
  o.seed = static_cast<std::uint64_t>(settings.seed);
  o.max_evaluations = settings.evaluations;
  // A rugged, noisy landscape (Fig. 4): stop on the budget, not on a flat stretch.
  o.stop_on_stagnation = false;
  o.tol_fun = 0.0;
  cmaes_ = std::make_unique<Cmaes>(space_.problem(start, settings.sigma0), o);
  const auto stages = settings.curriculum.empty() ? std::vector<CurriculumStage>{CurriculumStage{}} : settings.curriculum;
  for (const auto& st : stages)
    stage_models_.push_back(std::make_unique<model::RobotModel>(model.with_limits(st.joint_range_margin_rad, st.torque_limit_nm)));
  report_.budget = settings.evaluations;
}

rollout::Setup GaitOptimizer::stage_setup(const rollout::Setup& s, std::uint64_t evaluation, int stage) const {
  rollout::Setup out = s;
  const CurriculumStage st = settings_.curriculum.empty() ? CurriculumStage{} : settings_.curriculum[stage];
  if (st.noise_scale > 0) {
    rollout::SensorNoise n = rollout::SensorNoise::robot_like();
    n.visit([&](std::string_view name, double& v, const param::Range&) {
      if (name != "contact_force_n") v *= st.noise_scale;
    });
    out.simulation.sensor = n;
    // Each roll-out its own noise, reproducibly: a function of the run's seed and the
    // roll-out's number only.
    out.simulation.seed = std::fmod(settings_.seed * 1000003.0 + static_cast<double>(evaluation), 9007199254740992.0);
  }
  out.control.legs.stance_torque_limit_nm = std::min(out.control.legs.stance_torque_limit_nm, st.torque_limit_nm);
  return out;
}

const model::RobotModel& GaitOptimizer::stage_model() { return *stage_models_[stage_]; }

const CostBreakdown& GaitOptimizer::start_cost() {
  if (!start_evaluated_) {
    // Always the first stage's, as in a fresh run: a resumed run (in a later stage)
    // reports the same start cost.
    const auto m = evaluator_.run(*stage_models_[0], {stage_setup(start_, 0, 0)}, settings_.rollout_seconds);
    start_cost_ = rollout_cost(m[0], settings_.rollout_seconds, settings_.weights, settings_.targets);
    start_evaluated_ = true;
  }
  return start_cost_;
}

bool GaitOptimizer::finished() const { return cmaes_->stopped(); }

GenerationReport GaitOptimizer::step() {
  if (finished()) {
    report_.finished = true;
    report_.stop = cmaes_->stop_reason();
    return report_;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<Eigen::VectorXd>& xs = cmaes_->ask();
  std::vector<rollout::Setup> setups;
  setups.reserve(xs.size());
  const auto first_evaluation = static_cast<std::uint64_t>(cmaes_->evaluations()) + 1;
  for (std::size_t i = 0; i < xs.size(); ++i) setups.push_back(stage_setup(space_.apply(xs[i], start_), first_evaluation + i, stage_));
  std::vector<rollout::RolloutMetrics> metrics;
  std::vector<double> robust(xs.size(), 0.0), feasibility(xs.size(), 0.0);
  if (robust_enabled()) {
    const CurriculumStage st = settings_.curriculum.empty() ? CurriculumStage{} : settings_.curriculum[stage_];
    const auto scenarios =
        sample_scenarios(settings_.scenarios, start_, settings_.seed, cmaes_->generation() + 1, st.noise_scale,
                         st.disturbance_scale);
    const std::size_t k = scenarios.size();
    const auto all = evaluator_.run_scenarios(stage_model(), setups, scenarios, settings_.rollout_seconds);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      std::vector<double> c(k);
      bool any_fell = false;
      for (std::size_t j = 0; j < k; ++j) {
        c[j] = rollout_cost(all[i * k + j], settings_.rollout_seconds, settings_.weights, settings_.targets).total;
        any_fell |= all[i * k + j].fell;
      }
      feasibility[i] = feasibility_penalty(settings_.scenarios, all[i * k]);
      robust[i] = robust_cost(c, settings_.scenarios.worst_weight) + feasibility[i];
      // The record shows the first scenario's roll-out (the nominal one by default), and
      // counts the candidate as fallen if any of its roll-outs fell.
      metrics.push_back(all[i * k]);
      metrics.back().fell = metrics.back().fell || any_fell;
    }
  } else {
    metrics = evaluator_.run(stage_model(), setups, settings_.rollout_seconds);
  }

  std::vector<double> costs(xs.size());
  int successes = 0;
  double generation_best = std::numeric_limits<double>::infinity();
  const int generation = cmaes_->generation() + 1;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    RolloutRecord r;
    r.evaluation = static_cast<int>(first_evaluation + i);
    r.generation = generation;
    r.stage = stage_;
    r.cost = rollout_cost(metrics[i], settings_.rollout_seconds, settings_.weights, settings_.targets);
    if (robust_enabled()) {
      r.cost.terms["robust_over_nominal"] = robust[i] - feasibility[i] - r.cost.total;
      r.cost.terms["nominal_feasibility"] = feasibility[i];
      r.cost.total = robust[i];
    }
    r.fell = metrics[i].fell;
    r.flight_fraction = metrics[i].flight_fraction;
    r.mean_speed_mps = metrics[i].mean_speed_mps;
    r.x = xs[i];
    costs[i] = r.cost.total;
    successes += !r.fell;
    generation_best = std::min(generation_best, costs[i]);
    if (best_x_.size() == 0 || costs[i] < best_cost_) {
      best_cost_ = costs[i];
      best_x_ = xs[i];
    }
    history_.push_back(std::move(r));
  }
  cmaes_->tell(costs);

  report_.generation = generation;
  report_.evaluations = static_cast<int>(cmaes_->evaluations());
  report_.stage = stage_;
  report_.best_cost = best_cost_;
  report_.generation_best = generation_best;
  report_.median_cost = median(costs);
  report_.success_fraction = costs.empty() ? 0.0 : static_cast<double>(successes) / static_cast<double>(costs.size());
  report_.sigma = cmaes_->sigma();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  busy_s_ += wall;
  report_.evaluations_per_s = busy_s_ > 0 ? report_.evaluations / busy_s_ : 0.0;
  report_.eta_s = report_.evaluations_per_s > 0 ? (settings_.evaluations - report_.evaluations) / report_.evaluations_per_s : 0.0;
  report_.finished = cmaes_->stopped();
  report_.stop = cmaes_->stop_reason();

  // Curriculum: once enough of a generation succeeds, make the problem harder. Costs of
  // different stages do not compare, so the best so far starts over.
  if (stage_ + 1 < static_cast<int>(stage_models_.size()) && report_.success_fraction >= settings_.advance_success_fraction) {
    ++stage_;
    best_x_.resize(0);
  }
  return report_;
}

rollout::Setup GaitOptimizer::best_setup() const {
  if (best_x_.size() == 0) return start_;
  return space_.apply(best_x_, start_);
}

nlohmann::json GaitOptimizer::save() const {
  nlohmann::json j;
  j["cmaes"] = cmaes_->save();
  j["stage"] = stage_;
  j["best_x"] = std::vector<double>(best_x_.data(), best_x_.data() + best_x_.size());
  j["best_cost"] = best_cost_;
  j["free"] = space_.free_names();
  j["busy_s"] = busy_s_;
  return j;
}

void GaitOptimizer::restore(const nlohmann::json& j) {
  try {
    if (j.at("free").get<std::vector<std::string>>() != space_.free_names())
      throw CmaesError("the checkpoint's free parameters differ from this preset's optimization.free");
    auto cmaes = std::make_unique<Cmaes>(Cmaes::restore(j.at("cmaes")));
    const int stage = j.at("stage").get<int>();
    if (stage < 0 || stage >= static_cast<int>(stage_models_.size()))
      throw CmaesError("checkpoint stage " + std::to_string(stage) + " is outside the curriculum");
    const auto best = j.at("best_x").get<std::vector<double>>();
    cmaes_ = std::move(cmaes);
    // The restored run keeps its own budget.
    settings_.evaluations = static_cast<int>(cmaes_->options().max_evaluations);
    report_.budget = settings_.evaluations;
    stage_ = stage;
    best_x_ = Eigen::Map<const Eigen::VectorXd>(best.data(), static_cast<Eigen::Index>(best.size()));
    best_cost_ = j.at("best_cost").get<double>();
    busy_s_ = j.value("busy_s", 0.0);
  } catch (const nlohmann::json::exception& e) {
    throw CmaesError(std::string("damaged optimizer checkpoint: ") + e.what());
  }
}

}  // namespace pronk::optimize
