#include "optimize/gait_optimizer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "io/json_depth.h"
#include "io/one_line.h"
#include "io/read_file.h"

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
      feasibility[i] = feasibility_penalty(settings_.scenarios, std::span(all).subspan(i * k, k));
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
      r.cost.terms[kRobustCostTerms[0]] = robust[i] - feasibility[i] - r.cost.total;
      r.cost.terms[kRobustCostTerms[1]] = feasibility[i];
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

namespace {

// A checkpoint field's number, by name; nlohmann's get<int>() of 1e300 would be undefined.
const nlohmann::json& checkpoint_field(const nlohmann::json& j, const char* key) {
  if (!j.is_object()) throw CmaesError("the checkpoint must be a JSON object");
  const auto it = j.find(key);
  if (it == j.end()) throw CmaesError(std::string("the checkpoint has no ") + key);
  return *it;
}

double checkpoint_number(const nlohmann::json& j, const char* key) {
  if (!j.is_number() || !std::isfinite(j.get<double>()))
    throw CmaesError(std::string(key) + " must be a finite number");
  return j.get<double>();
}

// nlohmann's "[json.exception.parse_error.101] " tag means nothing to a person.
std::string without_json_tag(std::string why) {
  const auto close = why.find("] ");
  if (why.rfind("[json.exception.", 0) == 0 && close != std::string::npos) why.erase(0, close + 2);
  return why;
}

bool same_box(const CmaesProblem& a, const CmaesProblem& b) {
  return a.x0.size() == b.x0.size() && a.lower == b.lower && a.upper == b.upper && a.free == b.free;
}

}  // namespace

void GaitOptimizer::restore(const nlohmann::json& j) {
  // Everything is read and checked before anything is assigned: a damaged checkpoint
  // leaves the optimizer as it was.
  try {
    const nlohmann::json& free = checkpoint_field(j, "free");
    if (!free.is_array() || !std::all_of(free.begin(), free.end(), [](const auto& f) { return f.is_string(); }) ||
        free.get<std::vector<std::string>>() != space_.free_names())
      throw CmaesError("the checkpoint's free parameters differ from this preset's optimization.free");
    auto cmaes = std::make_unique<Cmaes>(Cmaes::restore(checkpoint_field(j, "cmaes")));
    // The search box comes from the preset: another one would hand out parameters of
    // another length or outside the preset's bounds.
    if (!same_box(cmaes->problem(), cmaes_->problem()))
      throw CmaesError("cmaes.problem's bounds differ from this preset's optimization.free bounds");
    if (cmaes->options().max_evaluations < 1 || cmaes->options().max_evaluations > kMaxEvaluations)
      throw CmaesError("cmaes.options.max_evaluations must be in [1, " + std::to_string(kMaxEvaluations) + "]");
    const nlohmann::json& jstage = checkpoint_field(j, "stage");
    const auto stages = static_cast<std::int64_t>(stage_models_.size());
    if (!jstage.is_number_integer() || jstage.get<std::int64_t>() < 0 || jstage.get<std::int64_t>() >= stages ||
        (jstage.is_number_unsigned() && jstage.get<std::uint64_t>() >= static_cast<std::uint64_t>(stages)))
      throw CmaesError("stage must be a whole number in [0, " + std::to_string(stages - 1) + "] (the curriculum's stages)");
    const int stage = jstage.get<int>();
    const nlohmann::json& jbest = checkpoint_field(j, "best_x");
    if (!jbest.is_array()) throw CmaesError("best_x must be an array of numbers");
    std::vector<double> best;
    for (const auto& v : jbest) best.push_back(checkpoint_number(v, "best_x[]"));
    const CmaesProblem& box = cmaes->problem();
    if (!best.empty() && static_cast<Eigen::Index>(best.size()) != box.x0.size())
      throw CmaesError("best_x must be empty or have " + std::to_string(box.x0.size()) + " entries (optimization.free)");
    for (std::size_t i = 0; i < best.size(); ++i)
      if (box.lower.size() > 0 && (best[i] < box.lower[i] || best[i] > box.upper[i]))
        throw CmaesError("best_x[" + std::to_string(i) + "] is outside the bounds of " + space_.free_names()[i]);
    // With no best yet the cost is not used (a fresh run's is 0).
    const double best_cost = best.empty() ? 0.0 : checkpoint_number(checkpoint_field(j, "best_cost"), "best_cost");
    const double busy = j.contains("busy_s") ? checkpoint_number(j["busy_s"], "busy_s") : 0.0;
    if (busy < 0) throw CmaesError("busy_s must be >= 0");

    cmaes_ = std::move(cmaes);
    // The restored run keeps its own budget.
    settings_.evaluations = static_cast<int>(cmaes_->options().max_evaluations);
    report_.budget = settings_.evaluations;
    stage_ = stage;
    best_x_ = Eigen::Map<const Eigen::VectorXd>(best.data(), static_cast<Eigen::Index>(best.size()));
    best_cost_ = best_cost;
    busy_s_ = busy;
  } catch (const nlohmann::json::exception& e) {
    throw CmaesError("damaged optimizer checkpoint: " + without_json_tag(e.what()));
  }
}

void GaitOptimizer::restore(std::string_view text, const std::string& source) {
  if (io::json_nesting_depth(text) > io::kMaxJsonDepth)
    throw CmaesError(io::one_line(source) + ": not a checkpoint: arrays and objects nest deeper than " +
                     std::to_string(io::kMaxJsonDepth) + " levels");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    // nlohmann quotes the bytes it stopped at ("last read: ..."): one line.
    throw CmaesError(io::one_line(source + ": not a valid checkpoint (JSON): " + without_json_tag(e.what())));
  }
  try {
    restore(j);
  } catch (const CmaesError& e) {
    throw CmaesError(io::one_line(source + ": " + e.what()));
  }
}

void GaitOptimizer::restore_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = io::read_file(path, kMaxCheckpointBytes, "pronk optimize checkpoint");
  } catch (const io::IoError& e) {
    throw CmaesError(e.what());
  }
  restore(text, path.string());
}

}  // namespace pronk::optimize
