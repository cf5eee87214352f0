#include "optimize/cmaes.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <climits>
#include <cmath>
#include <numeric>

namespace pronk::optimize {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxHistory = 20000;  // Hansen's cap for the stagnation window

std::string entry(const char* name, Eigen::Index i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

// Median of values (sorted copy; mean of the middle two for an even count).
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Quantile of sorted values by linear interpolation between order statistics.
double quantile(const std::vector<double>& sorted, double p) {
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

void validate_options(const CmaesOptions& o) {
  if (o.population != 0 && o.population < 2)
    throw CmaesError("cmaes: population must be 0 (default) or at least 2, got " + std::to_string(o.population));
  if (o.max_evaluations < 0) throw CmaesError("cmaes: max_evaluations must be >= 0 (0: no budget)");
  if (std::isnan(o.target_cost)) throw CmaesError("cmaes: target_cost must not be NaN");
  if (!(o.tol_fun >= 0.0)) throw CmaesError("cmaes: tol_fun must be >= 0");
  if (!(o.tol_x >= 0.0)) throw CmaesError("cmaes: tol_x must be >= 0");
  if (!(o.max_condition > 1.0)) throw CmaesError("cmaes: max_condition must be > 1");
  if (o.max_restarts < 0 || o.max_restarts > 30)
    throw CmaesError("cmaes: max_restarts must be in [0, 30], got " + std::to_string(o.max_restarts));
  if (o.max_resamples < 0) throw CmaesError("cmaes: max_resamples must be >= 0");
  if (!(o.penalty_weight >= 0.0) || !std::isfinite(o.penalty_weight))
    throw CmaesError("cmaes: penalty_weight must be finite and >= 0 (0: automatic)");
}

}  // namespace

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::none: return "none";
    case StopReason::target: return "target";
    case StopReason::budget: return "budget";
    case StopReason::tol_fun: return "tol_fun";
    case StopReason::tol_x: return "tol_x";
    case StopReason::stagnation: return "stagnation";
    case StopReason::condition: return "condition";
    case StopReason::numerical: return "numerical";
  }
  return "unknown";
}

Cmaes::Cmaes(CmaesProblem problem, CmaesOptions options)
    : problem_(std::move(problem)), options_(options), rng_(options.seed) {
  validate_options(options_);
  const Eigen::Index n = problem_.x0.size();
  if (n == 0) throw CmaesError("cmaes: x0 is empty");
  const bool has_box = problem_.lower.size() != 0 || problem_.upper.size() != 0;
  if (has_box && (problem_.lower.size() != n || problem_.upper.size() != n))
    throw CmaesError("cmaes: lower and upper must both be empty or have " + std::to_string(n) +
                     " entries like x0 (got " + std::to_string(problem_.lower.size()) + " and " +
                     std::to_string(problem_.upper.size()) + ")");
  if (!problem_.free.empty() && problem_.free.size() != static_cast<std::size_t>(n))
    throw CmaesError("cmaes: free must be empty or have " + std::to_string(n) + " entries like x0");
  if (!std::isfinite(problem_.sigma0) || problem_.sigma0 <= 0.0)
    throw CmaesError("cmaes: sigma0 must be finite and > 0");

  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = problem_.x0[i];
    if (!std::isfinite(x)) throw CmaesError("cmaes: " + entry("x0", i) + " is not finite");
    bool boxed = false;
    double lo = 0.0, up = 0.0;
    if (has_box) {
      lo = problem_.lower[i];
      up = problem_.upper[i];
      if (std::isnan(lo) || std::isnan(up) || lo > up)
        throw CmaesError("cmaes: " + entry("lower", i) + " must be <= " + entry("upper", i));
      const bool unbounded = lo == -kInf && up == kInf;
      if (!unbounded && (!std::isfinite(lo) || !std::isfinite(up)))
        throw CmaesError("cmaes: coordinate " + std::to_string(i) +
                         " has a one-sided bound; give both bounds finite or both infinite");
      if (!unbounded && (x < lo || x > up))
        throw CmaesError("cmaes: " + entry("x0", i) + " = " + std::to_string(x) + " is outside [" +
                         std::to_string(lo) + ", " + std::to_string(up) + "]");
      boxed = !unbounded;
    }
    const bool fixed = (boxed && lo == up) || (!problem_.free.empty() && !problem_.free[i]);
    if (fixed) continue;
    index_.push_back(static_cast<int>(i));
    boxed_.push_back(boxed);
  }
  n_ = static_cast<int>(index_.size());
  if (n_ == 0) throw CmaesError("cmaes: no free parameter (every coordinate is fixed)");
  offset_.resize(n_);
  scale_.resize(n_);
  y0_.resize(n_);
  for (int j = 0; j < n_; ++j) {
    const int i = index_[j];
    offset_[j] = boxed_[j] ? problem_.lower[i] : 0.0;
    scale_[j] = boxed_[j] ? problem_.upper[i] - problem_.lower[i] : 1.0;
    y0_[j] = (problem_.x0[i] - offset_[j]) / scale_[j];
  }

  lambda_ = options_.population > 0 ? options_.population
                                    : 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(n_))));
  best_x_ = problem_.x0;
  set_strategy();
  start_run();
  if (options_.max_evaluations > 0 && lambda_ > options_.max_evaluations) stop_ = StopReason::budget;
}

void Cmaes::set_strategy() {
  const double n = n_;
  mu_ = lambda_ / 2;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_[i] = std::log((lambda_ + 1) / 2.0) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mueff_ = 1.0 / weights_.squaredNorm();
  cc_ = (4.0 + mueff_ / n) / (n + 4.0 + 2.0 * mueff_ / n);
  cs_ = (mueff_ + 2.0) / (n + mueff_ + 5.0);
  c1_ = 2.0 / ((n + 1.3) * (n + 1.3) + mueff_);
  cmu_ = std::min(1.0 - c1_, 2.0 * (mueff_ - 2.0 + 1.0 / mueff_) / ((n + 2.0) * (n + 2.0) + mueff_));
  ds_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff_ - 1.0) / (n + 1.0)) - 1.0) + cs_;
  chi_n_ = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
}

void Cmaes::start_run() {
  m_ = y0_;
  sigma_ = problem_.sigma0;
  C_ = Eigen::MatrixXd::Identity(n_, n_);
  B_ = Eigen::MatrixXd::Identity(n_, n_);
  D_ = Eigen::VectorXd::Ones(n_);
  pc_ = Eigen::VectorXd::Zero(n_);
  ps_ = Eigen::VectorXd::Zero(n_);
  run_generation_ = 0;
  run_evaluations_ = 0;
  eigen_evaluations_ = 0;
  best_history_.clear();
  median_history_.clear();
  asked_ = false;
  samples_.clear();
  candidates_.clear();
}

Eigen::VectorXd Cmaes::clip(const Eigen::VectorXd& y) const {
  Eigen::VectorXd c = y;
  for (int j = 0; j < n_; ++j)
    if (boxed_[j]) c[j] = std::clamp(c[j], 0.0, 1.0);
  return c;
}

Eigen::VectorXd Cmaes::to_problem(const Eigen::VectorXd& y) const {
  Eigen::VectorXd x = problem_.x0;
  for (int j = 0; j < n_; ++j) {
    const int i = index_[j];
    x[i] = offset_[j] + scale_[j] * y[j];
    // Rounding in lower + 1.0 * (upper - lower) must not step outside the box.
    if (boxed_[j]) x[i] = std::clamp(x[i], problem_.lower[i], problem_.upper[i]);
  }
  return x;
}

Eigen::VectorXd Cmaes::mean() const { return to_problem(clip(m_)); }

double Cmaes::axis_ratio() const { return D_.maxCoeff() / D_.minCoeff(); }

Eigen::VectorXd Cmaes::standard_deviations() const { return sigma_ * C_.diagonal().cwiseSqrt(); }

const std::vector<Eigen::VectorXd>& Cmaes::ask() {
  if (stopped()) throw CmaesError(std::string("cmaes: ask() after the run stopped (") + to_string(stop_) + ")");
  if (asked_) return candidates_;
  samples_.assign(lambda_, Eigen::VectorXd());
  candidates_.assign(lambda_, Eigen::VectorXd());
  Eigen::VectorXd z(n_);
  for (int k = 0; k < lambda_; ++k) {
    Eigen::VectorXd y;
    for (int attempt = 0; attempt <= options_.max_resamples; ++attempt) {
      for (int j = 0; j < n_; ++j) z[j] = rng_.normal();
      y = m_ + sigma_ * (B_ * D_.cwiseProduct(z));
      bool inside = true;
      for (int j = 0; j < n_ && inside; ++j) inside = !boxed_[j] || (y[j] >= 0.0 && y[j] <= 1.0);
      if (inside) break;
    }
    candidates_[k] = to_problem(clip(y));
    samples_[k] = std::move(y);
  }
  asked_ = true;
  return candidates_;
}

double Cmaes::penalty_weight(std::span<const double> raw) const {
  if (options_.penalty_weight > 0.0) return options_.penalty_weight;
  std::vector<double> finite;
  for (double f : raw)
    if (std::isfinite(f)) finite.push_back(f);
  double spread = 1.0;
  if (!finite.empty()) {
    std::sort(finite.begin(), finite.end());
    // A flat generation (IQR 0) still needs a positive weight so that the penalty
    // breaks the tie in favour of the candidates inside the box.
    const double floor = 1e-12 * std::max(1.0, std::abs(quantile(finite, 0.5)));
    spread = std::max(quantile(finite, 0.75) - quantile(finite, 0.25), floor);
  }
  return 2.0 * spread / (sigma_ * sigma_ * C_.diagonal().mean());
}

void Cmaes::tell(std::span<const double> costs) {
  if (!asked_) throw CmaesError("cmaes: tell() without a population from ask()");
  if (costs.size() != static_cast<std::size_t>(lambda_))
    throw CmaesError("cmaes: tell() expects " + std::to_string(lambda_) + " costs (the population), got " +
                     std::to_string(costs.size()));

  std::vector<double> raw(lambda_), f(lambda_);
  last_penalties_.assign(lambda_, 0.0);
  bool any_outside = false;
  for (int k = 0; k < lambda_; ++k) {
    raw[k] = std::isnan(costs[k]) ? kInf : costs[k];
    any_outside = any_outside || (samples_[k] - clip(samples_[k])).squaredNorm() > 0.0;
  }
  const double w = any_outside ? penalty_weight(raw) : 0.0;
  for (int k = 0; k < lambda_; ++k) {
    const double violation = (samples_[k] - clip(samples_[k])).squaredNorm();
    if (violation > 0.0) last_penalties_[k] = w * violation;
    f[k] = raw[k] + last_penalties_[k];
    if (std::isnan(f[k])) f[k] = kInf;
  }
  std::vector<int> order(lambda_);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });

  for (int k = 0; k < lambda_; ++k) {
    if (raw[k] < best_cost_) {
      best_cost_ = raw[k];
      best_x_ = candidates_[k];
    }
  }
  evaluations_ += lambda_;
  run_evaluations_ += lambda_;
  ++generation_;
  ++run_generation_;
  asked_ = false;

  // Recombination: the new mean is the weighted mean of the mu best samples (c_m = 1).
  const Eigen::VectorXd m_old = m_;
  Eigen::MatrixXd steps(n_, mu_);  // (y_i:lambda - m_old) / sigma
  for (int i = 0; i < mu_; ++i) steps.col(i) = (samples_[order[i]] - m_old) / sigma_;
  const Eigen::VectorXd y_w = steps * weights_;
  m_ = m_old + sigma_ * y_w;

  // Cumulative step-size adaptation: evolution path in the isotropic C^-1/2 frame.
  const Eigen::VectorXd c_inv_sqrt_yw = B_ * (B_.transpose() * y_w).cwiseQuotient(D_);
  ps_ = (1.0 - cs_) * ps_ + std::sqrt(cs_ * (2.0 - cs_) * mueff_) * c_inv_sqrt_yw;
  const double ps_norm = ps_.norm();
  // h_sigma stalls the rank-one path while ||p_sigma|| is large, i.e. sigma is still
  // growing, so that C is not stretched along a direction sigma will cover anyway.
  const double ps_bias = std::sqrt(1.0 - std::pow(1.0 - cs_, 2.0 * run_generation_));
  const bool hsig = ps_norm / ps_bias / chi_n_ < 1.4 + 2.0 / (n_ + 1.0);
  pc_ = (1.0 - cc_) * pc_;
  if (hsig) pc_ += std::sqrt(cc_ * (2.0 - cc_) * mueff_) * y_w;

  // Covariance: rank-one update from p_c plus rank-mu update from the selected steps.
  const double delta_hsig = hsig ? 0.0 : cc_ * (2.0 - cc_);
  C_ = (1.0 - c1_ - cmu_ + c1_ * delta_hsig) * C_ + c1_ * (pc_ * pc_.transpose()) +
       cmu_ * (steps * weights_.asDiagonal() * steps.transpose());
  sigma_ *= std::exp((cs_ / ds_) * (ps_norm / chi_n_ - 1.0));

  best_history_.push_back(f[order[0]]);
  median_history_.push_back(median(f));
  if (best_history_.size() > kMaxHistory) {
    best_history_.pop_front();
    median_history_.pop_front();
  }

  // Lazy eigendecomposition: C changes by about c1 + cmu per generation, so B and D
  // are refreshed only every lambda / (c1 + cmu) / N / 10 evaluations (O(N^2) per sample).
  bool failed = false;
  if (static_cast<double>(run_evaluations_ - eigen_evaluations_) > lambda_ / (c1_ + cmu_) / n_ / 10.0)
    failed = !decompose();
  check_stop(failed, f[order.back()]);
}

bool Cmaes::decompose() {
  eigen_evaluations_ = run_evaluations_;
  // Roundoff makes the update slightly asymmetric; mirror the lower triangle.
  for (int r = 0; r < n_; ++r)
    for (int c = r + 1; c < n_; ++c) C_(r, c) = C_(c, r);
  if (!C_.allFinite()) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C_);
  if (eig.info() != Eigen::Success) return false;
  const Eigen::VectorXd& values = eig.eigenvalues();
  if (!(values.minCoeff() > 0.0) || !values.allFinite()) return false;
  B_ = eig.eigenvectors();
  D_ = values.cwiseSqrt();
  return true;
}

void Cmaes::check_stop(bool numerical_failure, double worst_cost) {
  if (best_cost_ < options_.target_cost) {
    stop_ = StopReason::target;
    return;
  }
  StopReason local = StopReason::none;
  if (numerical_failure || !std::isfinite(sigma_) || sigma_ <= 0.0 || !m_.allFinite() || !C_.allFinite()) {
    local = StopReason::numerical;
  } else if (axis_ratio() * axis_ratio() > options_.max_condition) {
    local = StopReason::condition;
  } else {
    bool tiny = true;
    for (int j = 0; j < n_ && tiny; ++j)
      tiny = sigma_ * std::max(std::abs(pc_[j]), std::sqrt(C_(j, j))) < options_.tol_x * problem_.sigma0;
    if (tiny) local = StopReason::tol_x;
  }
  const double n = n_;
  if (local == StopReason::none) {
    const auto window = static_cast<std::size_t>(10 + std::ceil(30.0 * n / lambda_));
    if (best_history_.size() >= window) {
      double lo = kInf, hi = -kInf;
      for (auto it = best_history_.end() - static_cast<std::ptrdiff_t>(window); it != best_history_.end(); ++it) {
        lo = std::min(lo, *it);
        hi = std::max(hi, *it);
      }
      hi = std::max(hi, worst_cost);  // all of the current generation (its best is in the history)
      if (hi - lo < options_.tol_fun) local = StopReason::tol_fun;
    }
  }
  if (local == StopReason::none && options_.stop_on_stagnation) {
    const auto min_len = static_cast<std::size_t>(120 + std::ceil(30.0 * n / lambda_));
    if (static_cast<std::size_t>(run_generation_) >= min_len) {
      const std::size_t len = std::min(
          best_history_.size(),
          std::max(min_len, static_cast<std::size_t>(std::ceil(0.2 * run_generation_))));
      const std::size_t part = std::max<std::size_t>(1, static_cast<std::size_t>(0.3 * len));
      auto no_progress = [&](const std::deque<double>& h) {
        const auto begin = h.end() - static_cast<std::ptrdiff_t>(len);
        const std::vector<double> first(begin, begin + static_cast<std::ptrdiff_t>(part));
        const std::vector<double> last(h.end() - static_cast<std::ptrdiff_t>(part), h.end());
        return median(last) >= median(first);
      };
      if (no_progress(best_history_) && no_progress(median_history_)) local = StopReason::stagnation;
    }
  }

  const auto fits = [&](std::int64_t lambda) {
    return options_.max_evaluations == 0 || evaluations_ + lambda <= options_.max_evaluations;
  };
  if (local == StopReason::none) {
    if (!fits(lambda_)) stop_ = StopReason::budget;
    return;
  }
  if (restarts_ < options_.max_restarts && lambda_ <= INT_MAX / 2 && fits(2 * static_cast<std::int64_t>(lambda_))) {
    ++restarts_;
    lambda_ *= 2;
    set_strategy();
    start_run();
    return;
  }
  stop_ = local;
}

void minimize(Cmaes& es, const std::function<double(const Eigen::VectorXd&)>& cost) {
  std::vector<double> costs;
  while (!es.stopped()) {
    const auto& population = es.ask();
    costs.resize(population.size());
    for (std::size_t k = 0; k < population.size(); ++k) costs[k] = cost(population[k]);
    es.tell(costs);
  }
}

}  // namespace pronk::optimize
