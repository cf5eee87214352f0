#pragma once
// CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772), the
// optimizer of the paper's Section III: (mu/mu_w, lambda) weighted recombination with
// log weights and mu = floor(lambda / 2), cumulative step-size adaptation, rank-one and
// rank-mu covariance updates, lazy eigendecomposition, lambda = 4 + floor(3 ln N).
//
// Ask/tell: ask() hands out a whole population, the caller evaluates it in any order
// (in parallel if it likes) and tell() takes the costs indexed like the population, so
// the run does not depend on the evaluation order. Ties in cost rank by index.
//
// Coordinates. The caller works in problem coordinates x. Internally the free bounded
// coordinates are normalised to their box, y = (x - lower) / (upper - lower) in [0, 1],
// so one sigma suits parameters of very different units; unbounded coordinates (the
// test functions) are used as they are. Fixed coordinates (lower == upper, or free[i]
// false) are not searched at all: N counts the free ones, and every candidate carries
// the fixed values of x0 unchanged.
//
// Bounds as in the paper: a sample that leaves the box is drawn again, up to
// max_resamples times; if it is still outside, the candidate handed out is the sample
// clipped into the box and tell() adds a penalty proportional to the squared distance
// between the sample and the box (the ranking and the update use the unclipped sample,
// so the distribution is pushed back inside rather than piling up on the boundary).
//
// Determinism: all random numbers come from random::Random (own generator and normal
// sampling), so a seed gives the same run wherever IEEE doubles and the C library's
// sqrt/log/exp agree. save() stores the whole state (doubles as hex floats, RNG
// included); restore() continues bit-identically to the uninterrupted run.
#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "random/random.h"

namespace pronk::optimize {

// Bad problem, options, call order or checkpoint; the message names the field.
class CmaesError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct CmaesProblem {
  Eigen::VectorXd x0;     // start; also the value of every fixed coordinate
  // Both empty: no box at all. Otherwise one entry per coordinate; a coordinate with
  // lower = -inf and upper = +inf is unbounded, one with lower == upper is fixed.
  // One-sided bounds are rejected (they cannot be normalised).
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  std::vector<bool> free;  // empty: every coordinate is free (unless lower == upper)
  // Initial step size: a fraction of the box width for bounded coordinates (0.2-0.3 is
  // Hansen's advice), in the coordinate's own units for unbounded ones.
  double sigma0 = 0.3;
};

struct CmaesOptions {
  int population = 0;                 // lambda of the first run; 0: 4 + floor(3 ln N)
  std::uint64_t seed = 1;
  // Evaluation budget counted across restarts; a generation that would exceed it is not
  // started, so the budget is never exceeded. 0: no budget.
  std::int64_t max_evaluations = 0;
  double target_cost = -std::numeric_limits<double>::infinity();  // stop once best < this
  // Range of the generation-best costs over the last 10 + ceil(30 N / lambda) generations
  // and of the current generation's costs below tol_fun.
  double tol_fun = 1e-12;
  // sigma * max(|p_c|, sqrt(diag C)) below tol_x * sigma0 in every coordinate.
  double tol_x = 1e-12;
  // Medians of the best and of the median costs over the last 30 % of a window (20 % of
  // the generations, at least 120 + 30 N / lambda) no better than over its first 30 %.
  bool stop_on_stagnation = true;
  double max_condition = 1e14;        // condition number of C
  // IPOP-CMA-ES (Auger & Hansen 2005): after a local stop (tol_fun, tol_x, stagnation,
  // condition) start again from x0 with sigma0 and twice the population, this many times.
  int max_restarts = 0;
  int max_resamples = 100;            // extra draws for a sample outside the box
  // Penalty per squared normalised distance to the box. 0: automatic, each generation
  // 2 * IQR(costs) / (sigma^2 * mean(diag C)) (Hansen et al. 2009, boundary handling).
  double penalty_weight = 0.0;
};

enum class StopReason { none, target, budget, tol_fun, tol_x, stagnation, condition, numerical };
const char* to_string(StopReason r);  // "none", "target", "budget", "tol_fun", ...

class Cmaes {
 public:
  Cmaes(CmaesProblem problem, CmaesOptions options);  // throws CmaesError

  // The current population in problem coordinates (inside the box, fixed coordinates
  // as in x0), valid until the next tell(). Calling ask() again before tell() returns
  // the same population. Throws CmaesError once stopped().
  const std::vector<Eigen::VectorXd>& ask();
  // Costs of the population handed out by ask(), in the same order. NaN ranks as +inf.
  // Updates the distribution, the best-so-far and the stop criteria; may restart (IPOP).
  void tell(std::span<const double> costs);

  bool stopped() const { return stop_ != StopReason::none; }
  StopReason stop_reason() const { return stop_; }

  int dimension() const { return n_; }                  // N: free coordinates
  int population_size() const { return lambda_; }       // lambda of the current run
  std::int64_t evaluations() const { return evaluations_; }  // across restarts
  int generation() const { return generation_; }        // across restarts
  int restarts() const { return restarts_; }
  double sigma() const { return sigma_; }               // in normalised coordinates
  Eigen::VectorXd mean() const;                         // problem coordinates, in the box
  double axis_ratio() const;                            // sqrt of cond(C)
  // sigma * sqrt(diag C): the search spread of each free parameter, normalised coordinates.
  Eigen::VectorXd standard_deviations() const;
  // Best evaluated candidate so far (across restarts) and its cost as told, without
  // penalty: every candidate handed out lies in the box, so its cost is a real one.
  const Eigen::VectorXd& best_x() const { return best_x_; }
  double best_cost() const { return best_cost_; }
  // Penalties tell() added to the last generation's costs (0 where inside the box).
  const std::vector<double>& last_penalties() const { return last_penalties_; }

  const CmaesProblem& problem() const { return problem_; }
  const CmaesOptions& options() const { return options_; }

  nlohmann::json save() const;
  static Cmaes restore(const nlohmann::json& state);  // throws CmaesError naming the field

 private:
  void set_strategy();   // constants that depend on N and lambda only
  void start_run();      // distribution back to x0, sigma0, C = I
  bool decompose();      // false if C lost positive definiteness
  void check_stop(bool numerical_failure, double worst_cost);  // worst of this generation
  Eigen::VectorXd to_problem(const Eigen::VectorXd& y) const;
  Eigen::VectorXd clip(const Eigen::VectorXd& y) const;
  double penalty_weight(std::span<const double> raw) const;

  CmaesProblem problem_;
  CmaesOptions options_;
  // Free coordinates: index in x, and the affine map y = (x - offset) / scale.
  std::vector<int> index_;
  Eigen::VectorXd offset_, scale_;
  std::vector<bool> boxed_;
  Eigen::VectorXd y0_;
  int n_ = 0;

  // Current run.
  int lambda_ = 0;
  int mu_ = 0;
  Eigen::VectorXd weights_;
  double mueff_ = 0, cs_ = 0, ds_ = 0, cc_ = 0, c1_ = 0, cmu_ = 0, chi_n_ = 0;
  Eigen::VectorXd m_;
  double sigma_ = 0;
  Eigen::MatrixXd C_, B_;
  Eigen::VectorXd D_;  // square roots of the eigenvalues of C
  Eigen::VectorXd pc_, ps_;
  int run_generation_ = 0;
  std::int64_t run_evaluations_ = 0;
  std::int64_t eigen_evaluations_ = 0;  // run_evaluations_ at the last decomposition
  std::deque<double> best_history_, median_history_;  // per generation of this run

  // Whole optimization.
  random::Random rng_;
  std::int64_t evaluations_ = 0;
  int generation_ = 0;
  int restarts_ = 0;
  Eigen::VectorXd best_x_;
  double best_cost_ = std::numeric_limits<double>::infinity();
  StopReason stop_ = StopReason::none;

  // Population between ask() and tell().
  bool asked_ = false;
  std::vector<Eigen::VectorXd> samples_;     // y, unclipped, N each
  std::vector<Eigen::VectorXd> candidates_;  // x handed out
  std::vector<double> last_penalties_;
};

// Serial ask/tell loop until a stop criterion; for tests, benchmarks and cheap costs.
void minimize(Cmaes& es, const std::function<double(const Eigen::VectorXd&)>& cost);

}  // namespace pronk::optimize
