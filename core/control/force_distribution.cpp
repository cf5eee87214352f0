#include "control/force_distribution.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "control/force_distribution_qp.h"
#include "control/ipopt_force_solver.h"

namespace pronk::control {
namespace {

Mat3 cross_matrix(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(),   //
      v.z(), 0.0, -v.x(),    //
      -v.y(), v.x(), 0.0;
  return m;
}

bool finite(double v) { return std::isfinite(v); }

bool torque_limits_valid(const TorqueLimits& t) {
  if (!t.jacobian.allFinite() || !t.tau_offset.allFinite()) return false;
  for (int j = 0; j < 3; ++j) {
    const double lo = t.tau_min(j), hi = t.tau_max(j);
    if (std::isnan(lo) || std::isnan(hi)) return false;
    if (lo == std::numeric_limits<double>::infinity() || hi == -std::numeric_limits<double>::infinity())
      return false;
    if (lo > hi) return false;
  }
  return true;
}

// Below this a normal or a torque row is treated as zero.
constexpr double kTinyNorm = 1e-12;

// Appends the row coeffs . F >= rhs on the force block at column_offset, scaled to unit norm. A
// zero row that is satisfied says nothing and is skipped; a violated one is kept so that
// the solver reports the problem infeasible.
void add_row(DenseQp& qp, int& m, const Vec3& coeffs, double rhs, int column_offset) {
  const double norm = coeffs.norm();
  if (norm <= kTinyNorm && rhs <= 0.0) return;
  qp.c.row(m).setZero();
  if (norm > kTinyNorm) {
    qp.c.row(m).segment<3>(column_offset) = coeffs.transpose() / norm;
    qp.d(m) = rhs / norm;
  } else {
    qp.d(m) = rhs;
  }
  ++m;
}

// Rows of one foot's friction pyramid and minimum normal force, on the foot's 3 force
// variables at column_offset (kind/foot bookkeeping is the caller's).
template <typename Tag>
void add_contact_rows(DenseQp& qp, int& m, const StanceFoot& foot, int column_offset, Tag&& tag) {
  const Vec3 n = foot.normal.normalized();
  const auto [t1, t2] = friction_tangents(n);
  const double mu = pyramid_mu(foot.mu);
  add_row(qp, m, n, foot.f_min, column_offset);
  tag(detail::RowKind::Normal);
  for (const Vec3& t : {t1, t2}) {
    for (double sign : {-1.0, 1.0}) {
      add_row(qp, m, mu * n + sign * t, 0.0, column_offset);
      tag(detail::RowKind::Pyramid);
    }
  }
}

}  // namespace

int ForceDistributionProblem::add_foot(const StanceFoot& foot) {
  if (num_feet < 0 || num_feet >= kMaxStanceFeet) return -1;
  feet[num_feet] = foot;
  return num_feet++;
}

const char* to_string(ForceDistributionStatus status) {
  switch (status) {
    case ForceDistributionStatus::Ok: return "ok";
    case ForceDistributionStatus::InfeasibleLeastViolation: return "infeasible-least-violation";
    case ForceDistributionStatus::NoStanceLegs: return "no-stance-legs";
    case ForceDistributionStatus::InvalidInput: return "invalid-input";
    case ForceDistributionStatus::SolverFailed: return "solver-failed";
  }
  return "unknown";
}

FootForces ForceDistributionResult::zero_forces() {
  FootForces f;
  for (Vec3& v : f) v.setZero();
  return f;
}

std::pair<Vec3, Vec3> friction_tangents(const Vec3& normal) {
  const Vec3 n = normal.normalized();
  // cos(25 deg) ~ 0.9: closer to x than that, projecting x onto the plane loses precision.
  const Vec3 axis = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = (axis - axis.dot(n) * n).normalized();
  return {t1, n.cross(t1)};
}

double pyramid_mu(double mu) { return mu / std::sqrt(2.0); }

double force_distribution_objective(const ForceDistributionProblem& problem, const FootForces& forces) {
  Vec6 residual;
  residual.head<3>() = -problem.force_desired;
  residual.tail<3>() = -problem.torque_desired;
  double regulariser = 0.0;
  for (int i = 0; i < problem.num_feet; ++i) {
    residual.head<3>() += forces[i];
    residual.tail<3>() += problem.feet[i].r.cross(forces[i]);
    regulariser += forces[i].cwiseAbs2().dot(problem.w_diag);
  }
  return residual.cwiseAbs2().dot(problem.s_diag) + regulariser;
}

namespace detail {

bool is_valid(const ForceDistributionProblem& p) {
  if (p.num_feet < 0 || p.num_feet > kMaxStanceFeet) return false;
  if (!p.force_desired.allFinite() || !p.torque_desired.allFinite()) return false;
  if (!p.s_diag.allFinite() || (p.s_diag.array() < 0.0).any()) return false;
  if (!p.w_diag.allFinite() || (p.w_diag.array() <= 0.0).any()) return false;
  for (int i = 0; i < p.num_feet; ++i) {
    const StanceFoot& f = p.feet[i];
    if (!f.r.allFinite() || !f.normal.allFinite() || f.normal.norm() < 1e-9) return false;
    if (!finite(f.mu) || f.mu < 0.0 || !finite(f.f_min) || f.f_min < 0.0) return false;
    if (f.torque_limits && !torque_limits_valid(*f.torque_limits)) return false;
  }
  return true;
}

void build_force_qp(const ForceDistributionProblem& p, ForceQp& out) {
  const int k = p.num_feet;
  const int n = 3 * k;
  DenseQp& qp = out.qp;
  const Vec3 s_force = p.s_diag.head<3>(), s_torque = p.s_diag.tail<3>();

  // H = A^T S A + W blockwise: H_ij = S_F + [r_i]x^T S_T [r_j]x (+ W on the diagonal).
  std::array<Mat3, kMaxStanceFeet> cross, weighted_cross;
  for (int i = 0; i < k; ++i) {
    cross[i] = cross_matrix(p.feet[i].r);
    weighted_cross[i] = s_torque.asDiagonal() * cross[i];
  }
  qp.hessian.resize(n, n);
  qp.gradient.resize(n);
  const Vec3 weighted_force = s_force.cwiseProduct(p.force_desired);
  const Vec3 weighted_torque = s_torque.cwiseProduct(p.torque_desired);
  for (int i = 0; i < k; ++i) {
    for (int j = i; j < k; ++j) {
      Mat3 block = cross[i].transpose() * weighted_cross[j];
      if (i == j) block.diagonal() += s_force + p.w_diag;
      else block.diagonal() += s_force;
      qp.hessian.block<3, 3>(3 * i, 3 * j) = block;
      qp.hessian.block<3, 3>(3 * j, 3 * i) = block.transpose();
    }
    qp.gradient.segment<3>(3 * i) = -(weighted_force + cross[i].transpose() * weighted_torque);
  }
  out.constant = p.force_desired.dot(weighted_force) + p.torque_desired.dot(weighted_torque);

  qp.c.resize(kQpMaxConstraints, n);
  qp.d.resize(kQpMaxConstraints);
  int m = 0;
  for (int i = 0; i < k; ++i) {
    const StanceFoot& foot = p.feet[i];
    const int offset = 3 * i;
    int rows_before = m;
    auto tag = [&](RowKind kind) {
      for (; rows_before < m; ++rows_before) {
        out.kind[rows_before] = kind;
        out.foot[rows_before] = i;
      }
    };
    add_contact_rows(qp, m, foot, offset, tag);
    if (foot.torque_limits) {
      const TorqueLimits& t = *foot.torque_limits;
      for (int j = 0; j < 3; ++j) {
        // tau_j = -J_j . F + offset_j, J_j the j-th column of J.
        const Vec3 column = t.jacobian.col(j);
        if (std::isfinite(t.tau_min(j))) add_row(qp, m, -column, t.tau_min(j) - t.tau_offset(j), offset);
        if (std::isfinite(t.tau_max(j))) add_row(qp, m, column, t.tau_offset(j) - t.tau_max(j), offset);
      }
      tag(RowKind::Torque);
    }
  }
  qp.c.conservativeResize(m, n);
  qp.d.conservativeResize(m);
}

// The least-violating force of one foot: variables y = [F; e] with e the torque excess
// beyond the limits, minimise |e|^2 + eps |F|^2 subject to the friction pyramid,
// F_n >= F_min and tau(F) - e within the limits. Always feasible.
static bool least_violating_force(const StanceFoot& foot, const QpSettings& settings, Vec3& force,
                                  int& iterations) {
  constexpr double kForceWeight = 1e-6;   // picks the smallest force among equal excesses
  const TorqueLimits& t = *foot.torque_limits;
  DenseQp qp;
  qp.hessian = QpMatrix::Zero(6, 6);
  qp.hessian.diagonal() << kForceWeight, kForceWeight, kForceWeight, 1.0, 1.0, 1.0;
  qp.gradient = QpVector::Zero(6);
  qp.c.resize(11, 6);
  qp.d.resize(11);
  int m = 0;
  add_contact_rows(qp, m, foot, 0, [](RowKind) {});
  for (int j = 0; j < 3; ++j) {
    const Vec3 column = t.jacobian.col(j);
    // Rows on [F; e]: -J_j . F - e_j >= tau_min - offset and J_j . F + e_j >= offset - tau_max.
    for (double sign : {-1.0, 1.0}) {
      const double bound = sign < 0 ? t.tau_min(j) - t.tau_offset(j) : t.tau_offset(j) - t.tau_max(j);
      if (!std::isfinite(bound)) continue;
      Eigen::Matrix<double, 6, 1> row = Eigen::Matrix<double, 6, 1>::Zero();
      row.head<3>() = sign * column;
      row(3 + j) = sign;
      const double norm = row.norm();
      qp.c.row(m) = row.transpose() / norm;
      qp.d(m) = bound / norm;
      ++m;
    }
  }
  qp.c.conservativeResize(m, 6);
  qp.d.conservativeResize(m);
  const QpSolution sol = solve_dense_qp(qp, settings);
  iterations += sol.iterations;
  if (sol.status != QpStatus::Optimal) return false;
  force = sol.x.head<3>();
  return true;
}

LimitRelaxation relax_torque_limits(ForceDistributionProblem& p, const QpSettings& settings) {
  LimitRelaxation out;
  for (int i = 0; i < p.num_feet; ++i) {
    StanceFoot& foot = p.feet[i];
    const Vec3 n = foot.normal.normalized();
    Vec3 force = foot.f_min * n;   // meets F_min and friction; the answer without torque limits
    if (foot.torque_limits) {
      if (!least_violating_force(foot, settings, force, out.iterations)) force = foot.f_min * n;
      TorqueLimits& t = *foot.torque_limits;
      const Vec3 tau = -t.jacobian.transpose() * force + t.tau_offset;
      for (int j = 0; j < 3; ++j) {
        // A margin beyond the force's own torque keeps the widened set from being a
        // single point for the solver.
        const double margin = 1e-9 * (1.0 + std::abs(tau(j)));
        const double above = tau(j) - t.tau_max(j), below = t.tau_min(j) - tau(j);
        if (above > 0.0) {
          t.tau_max(j) = tau(j) + margin;
          out.widened = true;
          out.infeasible |= above > kInfeasibleExcessNm;
        }
        if (below > 0.0) {
          t.tau_min(j) = tau(j) - margin;
          out.widened = true;
          out.infeasible |= below > kInfeasibleExcessNm;
        }
      }
    }
    out.least_violating[i] = force;
  }
  return out;
}

FootForces forces_from_vector(const QpVector& x, int num_feet) {
  FootForces f = ForceDistributionResult::zero_forces();
  for (int i = 0; i < num_feet; ++i) f[i] = x.segment<3>(3 * i);
  return f;
}

ForceDistributionResult make_result(const ForceDistributionProblem& p, const FootForces& forces,
                                    ForceDistributionStatus status, int iterations) {
  ForceDistributionResult r;
  r.num_feet = p.num_feet;
  r.status = status;
  r.iterations = iterations;
  for (int i = 0; i < p.num_feet; ++i) {
    r.forces[i] = forces[i];
    r.net_force += forces[i];
    r.net_torque += p.feet[i].r.cross(forces[i]);
  }
  r.objective = force_distribution_objective(p, r.forces);
  return r;
}

ForceDistributionResult invalid_input_result() {
  ForceDistributionResult r;
  r.status = ForceDistributionStatus::InvalidInput;
  return r;
}

ForceDistributionResult no_stance_result(const ForceDistributionProblem& p) {
  ForceDistributionResult r;
  r.status = ForceDistributionStatus::NoStanceLegs;
  r.objective = force_distribution_objective(p, r.forces);
  return r;
}

}  // namespace detail

ForceDistributionResult ActiveSetForceSolver::solve(const ForceDistributionProblem& problem) const {
  using detail::make_result;
  using Status = ForceDistributionStatus;
  if (!detail::is_valid(problem)) return detail::invalid_input_result();
  if (problem.num_feet == 0) return detail::no_stance_result(problem);

  detail::ForceQp fq;
  detail::build_force_qp(problem, fq);
  QpSolution sol = solve_dense_qp(fq.qp, settings_);
  int iterations = sol.iterations;
  if (sol.status == QpStatus::Optimal)
    return make_result(problem, detail::forces_from_vector(sol.x, problem.num_feet), Status::Ok, iterations);

  // Infeasible (or a numerical failure): widen the limits that no force can meet.
  ForceDistributionProblem relaxed = problem;
  const detail::LimitRelaxation relaxation = detail::relax_torque_limits(relaxed, settings_);
  iterations += relaxation.iterations;
  const Status relaxed_status = relaxation.infeasible ? Status::InfeasibleLeastViolation : Status::Ok;
  if (relaxation.widened) {
    detail::build_force_qp(relaxed, fq);
    sol = solve_dense_qp(fq.qp, settings_);
    iterations += sol.iterations;
    if (sol.status == QpStatus::Optimal)
      return make_result(problem, detail::forces_from_vector(sol.x, problem.num_feet), relaxed_status,
                         iterations);
  }
  return make_result(problem, relaxation.least_violating,
                     relaxation.infeasible ? Status::InfeasibleLeastViolation : Status::SolverFailed, iterations);
}

std::unique_ptr<ForceDistributionSolver> make_force_solver(ForceSolverKind kind) {
  switch (kind) {
    case ForceSolverKind::ActiveSet: return std::make_unique<ActiveSetForceSolver>();
    case ForceSolverKind::IpoptPyramid: return std::make_unique<IpoptForceSolver>(IpoptSettings{FrictionModel::Pyramid});
    case ForceSolverKind::IpoptCone: return std::make_unique<IpoptForceSolver>(IpoptSettings{FrictionModel::Cone});
  }
  return std::make_unique<ActiveSetForceSolver>();
}

}  // namespace pronk::control
