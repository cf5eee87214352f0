#pragma once
// A small dense strictly convex QP solver on Eigen: the dual active-set method of
// Goldfarb and Idnani (1983), "A numerically stable dual method for solving strictly
// convex quadratic programs".
//
//   minimise 1/2 x^T H x + g^T x   subject to   C x >= d   (row-wise)
//
// H must be symmetric positive definite. The method starts at the unconstrained minimum
// and adds the most violated constraint until none is violated; every iterate is dual
// feasible, so no feasible starting point (phase 1) is needed, and an empty feasible set
// is detected when a violated constraint cannot be added.
//
// Sizes are bounded (kQpMaxVariables, kQpMaxConstraints) so that every matrix lives
// inside its Eigen object: a solve never touches the heap, which matters because the
// force distribution runs it in every control tick of every roll-out.
#include <Eigen/Core>

namespace pronk::control {

inline constexpr int kQpMaxVariables = 12;     // four stance feet, three force components each
inline constexpr int kQpMaxConstraints = 48;   // per foot: normal, 4 pyramid faces, 6 torque limits

using QpMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kQpMaxVariables, kQpMaxVariables>;
using QpVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kQpMaxVariables, 1>;
using QpConstraintMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kQpMaxConstraints, kQpMaxVariables>;
using QpConstraintVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kQpMaxConstraints, 1>;

struct DenseQp {
  QpMatrix hessian;              // H (n x n), symmetric positive definite
  QpVector gradient;             // g (n)
  QpConstraintMatrix c;          // C (m x n); rows should have comparable norms (e.g. unit)
  QpConstraintVector d;          // d (m)
};

struct QpSettings {
  // A constraint counts as violated when c_j x - d_j < -violation_tolerance (in the units
  // of the rows; with unit rows, the units of x).
  double violation_tolerance = 1e-10;
  int max_iterations = 200;      // constraint additions plus removals
};

enum class QpStatus {
  Optimal,          // x is the minimiser, multipliers satisfy the KKT conditions
  Infeasible,       // no x satisfies C x >= d; x is the last iterate (finite)
  NotConvex,        // H is not positive definite (or not finite); x is zero
  IterationLimit,   // max_iterations reached; x is the last iterate (finite, maybe infeasible)
  InvalidInput,     // dimensions inconsistent or above the compile-time bounds, or a
                    // non-finite entry; x is empty
};

struct QpSolution {
  QpVector x;
  // One Lagrange multiplier per constraint row (>= 0, zero for inactive rows):
  // H x + g = C^T multipliers at an optimum.
  QpConstraintVector multipliers;
  QpStatus status = QpStatus::InvalidInput;
  int iterations = 0;
  int active_constraints = 0;
};

QpSolution solve_dense_qp(const DenseQp& qp, const QpSettings& settings = {});

}  // namespace pronk::control
