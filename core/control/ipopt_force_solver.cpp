#include "control/ipopt_force_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <cmath>
#include <mutex>
#include <sstream>
#include <vector>

#include "control/force_distribution_qp.h"

namespace pronk::control {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr Number kIpoptInfinity = 2e19;   // beyond Ipopt's default nlp_upper_bound_inf (1e19)

// One linear row coeffs . F_foot >= lower.
struct LinearRow {
  int foot;
  Vec3 coeffs;
  double lower;
};

// One friction cone row of a foot in a smooth concave form,
//   g(F) = mu (n . F) - sqrt((t1 . F)^2 + (t2 . F)^2 + delta^2) >= 0.
// The usual smooth form mu^2 F_n^2 - |F_t|^2 >= 0 has an indefinite Hessian: Ipopt then
// regularises every step and crawls (or stops "acceptable" far from the optimum) along
// the directions the small W leaves nearly flat. This g is concave, so the Lagrangian
// stays convex. It is stricter than the cone, |F_t| <= sqrt(mu^2 F_n^2 - delta^2), so
// its forces never leave the cone, and the gap delta^2 / (2 mu F_n) is ~1e-8 N at delta =
// 1e-4 N.
struct ConeRow {
  static constexpr double kDelta = 1e-4;   // [N]
  int foot;
  Vec3 n, t1, t2;
  double mu;
  double tangential_norm(const Number* x) const {
    const Eigen::Map<const Vec3> f(x + 3 * foot);
    const double a = t1.dot(f), b = t2.dot(f);
    return std::sqrt(a * a + b * b + kDelta * kDelta);
  }
  Number value(const Number* x) const {
    const Eigen::Map<const Vec3> f(x + 3 * foot);
    return mu * n.dot(f) - tangential_norm(x);
  }
  Vec3 gradient(const Number* x) const {
    const Eigen::Map<const Vec3> f(x + 3 * foot);
    return mu * n - (t1.dot(f) * t1 + t2.dot(f) * t2) / tangential_norm(x);
  }
  Mat3 hessian(const Number* x) const {
    // -(P / s - (P f)(P f)^T / s^3) with P = t1 t1^T + t2 t2^T, s the smoothed |F_t|.
    const Eigen::Map<const Vec3> f(x + 3 * foot);
    const double s = tangential_norm(x);
    const Mat3 P = t1 * t1.transpose() + t2 * t2.transpose();
    const Vec3 pf = P * f;
    return -(P / s - pf * pf.transpose() / (s * s * s));
  }
};

// The force distribution as an Ipopt NLP: objective x^T H x + 2 g^T x + b^T S b (the
// paper's, with H and g from the shared QP form), the QP's linear rows (all but the
// pyramid in Cone mode) and, in Cone mode, one cone row per foot.
class ForceNlp final : public Ipopt::TNLP {
 public:
  ForceNlp(const ForceDistributionProblem& problem, FrictionModel friction) {
    detail::ForceQp fq;
    detail::build_force_qp(problem, fq);
    n_ = static_cast<int>(fq.qp.hessian.rows());
    hessian_ = fq.qp.hessian;
    gradient_ = fq.qp.gradient;
    constant_ = fq.constant;
    for (int j = 0; j < fq.qp.c.rows(); ++j) {
      if (friction == FrictionModel::Cone && fq.kind[j] == detail::RowKind::Pyramid) continue;
      const int foot = fq.foot[j];
      linear_.push_back({foot, fq.qp.c.row(j).segment<3>(3 * foot).transpose(), fq.qp.d(j)});
    }
    if (friction == FrictionModel::Cone) {
      for (int i = 0; i < problem.num_feet; ++i) {
        const StanceFoot& foot = problem.feet[i];
        const Vec3 n = foot.normal.normalized();
        const auto [t1, t2] = friction_tangents(n);
        cone_.push_back({i, n, t1, t2, foot.mu});
      }
    }
    start_.resize(n_);
    for (int i = 0; i < problem.num_feet; ++i) {
      // Strictly inside the cone and above F_min: an interior start for both models.
      const Vec3 f = (problem.feet[i].f_min + 10.0) * problem.feet[i].normal.normalized();
      for (int a = 0; a < 3; ++a) start_[3 * i + a] = f(a);
    }
    solution_ = start_;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = n_;
    m = static_cast<Index>(linear_.size() + cone_.size());
    nnz_jac_g = 3 * m;
    nnz_h_lag = n_ * (n_ + 1) / 2;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -kIpoptInfinity;
      x_u[i] = kIpoptInfinity;
    }
    Index row = 0;
    for (const LinearRow& r : linear_) {
      g_l[row] = r.lower;
      g_u[row++] = kIpoptInfinity;
    }
    for (std::size_t c = 0; c < cone_.size(); ++c) {
      g_l[row] = 0.0;
      g_u[row++] = kIpoptInfinity;
    }
    return row == m;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = start_[i];
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    obj = v.dot(hessian_ * v) + 2.0 * gradient_.dot(v) + constant_;
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    Eigen::Map<Eigen::VectorXd>(grad, n) = 2.0 * (hessian_ * v + gradient_);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    Index row = 0;
    for (const LinearRow& r : linear_) g[row++] = r.coeffs.dot(Eigen::Map<const Vec3>(x + 3 * r.foot));
    for (const ConeRow& c : cone_) g[row++] = c.value(x);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* i_row, Index* j_col, Number* values) override {
    Index k = 0, row = 0;
    if (values == nullptr) {
      auto structure = [&](int foot) {
        for (int a = 0; a < 3; ++a, ++k) {
          i_row[k] = row;
          j_col[k] = 3 * foot + a;
        }
        ++row;
      };
      for (const LinearRow& r : linear_) structure(r.foot);
      for (const ConeRow& c : cone_) structure(c.foot);
      return true;
    }
    for (const LinearRow& r : linear_)
      for (int a = 0; a < 3; ++a) values[k++] = r.coeffs(a);
    for (const ConeRow& c : cone_) {
      const Vec3 grad = c.gradient(x);
      for (int a = 0; a < 3; ++a) values[k++] = grad(a);
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index,
              Index* i_row, Index* j_col, Number* values) override {
    Index k = 0;
    if (values == nullptr) {
      for (int r = 0; r < n_; ++r)
        for (int c = 0; c <= r; ++c, ++k) {
          i_row[k] = r;
          j_col[k] = c;
        }
      return true;
    }
    Eigen::MatrixXd h = 2.0 * obj_factor * hessian_;
    const Index first_cone = static_cast<Index>(linear_.size());
    for (std::size_t c = 0; c < cone_.size(); ++c)
      h.block<3, 3>(3 * cone_[c].foot, 3 * cone_[c].foot) += lambda[first_cone + c] * cone_[c].hessian(x);
    for (int r = 0; r < n_; ++r)
      for (int c = 0; c <= r; ++c) values[k++] = h(r, c);
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution_.assign(x, x + n);
  }

  const std::vector<double>& solution() const { return solution_; }

 private:
  int n_ = 0;
  Eigen::MatrixXd hessian_;
  Eigen::VectorXd gradient_;
  double constant_ = 0.0;
  std::vector<LinearRow> linear_;
  std::vector<ConeRow> cone_;
  std::vector<double> start_, solution_;
};

std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

ForceDistributionResult IpoptForceSolver::solve(const ForceDistributionProblem& problem) const {
  using Status = ForceDistributionStatus;
  if (!detail::is_valid(problem)) return detail::invalid_input_result();
  if (problem.num_feet == 0) return detail::no_stance_result(problem);

  // Infeasible limits get the same widening as in the active-set solver; limits that are
  // met (up to rounding) are left exactly as given so that both solve the same QP.
  ForceDistributionProblem relaxed = problem;
  const detail::LimitRelaxation relaxation = detail::relax_torque_limits(relaxed, QpSettings{});
  const ForceDistributionProblem& solved = relaxation.infeasible ? relaxed : problem;

  Ipopt::SmartPtr<ForceNlp> nlp = new ForceNlp(solved, settings_.friction);
  std::lock_guard<std::mutex> lock(ipopt_mutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& options = *app->Options();
  options.SetIntegerValue("print_level", 0);
  options.SetStringValue("sb", "yes");   // no banner
  options.SetStringValue("linear_solver", "mumps");
  options.SetNumericValue("tol", settings_.tolerance);
  options.SetIntegerValue("max_iter", settings_.max_iterations);
  // Ipopt relaxes bounds by 1e-8 relative by default, which would let F_n fall below
  // F_min by that much; the comparison with the active-set solver needs them exact.
  options.SetNumericValue("bound_relax_factor", 0.0);
  options.SetStringValue("mu_strategy", "adaptive");
  // W = 1e-5 I leaves directions in which the objective is nearly flat; Ipopt's
  // "acceptable" stop (which ignores dual infeasibility) can end there far from the
  // optimum, so it is off and only a full Solve_Succeeded counts as a solution.
  options.SetIntegerValue("acceptable_iter", 0);
  if (settings_.friction == FrictionModel::Pyramid) {
    options.SetStringValue("hessian_constant", "yes");
    options.SetStringValue("jac_c_constant", "yes");
    options.SetStringValue("jac_d_constant", "yes");
  }
  std::istringstream no_options_file;
  if (app->Initialize(no_options_file) != Ipopt::Solve_Succeeded)
    return detail::make_result(problem, relaxation.least_violating, Status::SolverFailed, 0);
  const Ipopt::ApplicationReturnStatus ipopt_status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  const int iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;

  FootForces forces = ForceDistributionResult::zero_forces();
  const std::vector<double>& x = nlp->solution();
  bool finite = true;
  for (int i = 0; i < problem.num_feet; ++i) {
    forces[i] = Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    finite &= forces[i].allFinite();
  }
  const bool converged = ipopt_status == Ipopt::Solve_Succeeded;
  if (!converged || !finite)
    return detail::make_result(problem, relaxation.least_violating, Status::SolverFailed, iterations);
  return detail::make_result(problem, forces, relaxation.infeasible ? Status::InfeasibleLeastViolation : Status::Ok,
                             iterations);
}

}  // namespace pronk::control
