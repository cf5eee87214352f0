#pragma once
// Internal to pronk_control: the force distribution problem in the QP form both solvers
// share, input validation and the treatment of infeasible torque limits.
#include <array>

#include "control/active_set_qp.h"
#include "control/force_distribution.h"

namespace pronk::control::detail {

enum class RowKind : unsigned char { Normal, Pyramid, Torque };

// minimise 1/2 x^T H x + g^T x s.t. C x >= d with H = A^T S A + W, g = -A^T S b, so
// that the paper's objective is 2 (1/2 x^T H x + g^T x) + b^T S b. Rows are scaled to
// unit norm (rows that are identically zero and satisfied are left out).
struct ForceQp {
  DenseQp qp;
  std::array<RowKind, kQpMaxConstraints> kind{};
  std::array<int, kQpMaxConstraints> foot{};
  double constant = 0.0;   // b^T S b
};

// The ranges documented in force_distribution.h; false means InvalidInput.
bool is_valid(const ForceDistributionProblem& problem);
// Requires is_valid(problem) and problem.num_feet >= 1.
void build_force_qp(const ForceDistributionProblem& problem, ForceQp& out);

// Each foot's least-violating force (see force_distribution.h) and the torque limits of
// `problem` widened to include it.
struct LimitRelaxation {
  FootForces least_violating = ForceDistributionResult::zero_forces();
  bool widened = false;      // some limit moved (possibly only by rounding)
  bool infeasible = false;   // some limit had to move by more than kInfeasibleExcessNm
  int iterations = 0;
};
inline constexpr double kInfeasibleExcessNm = 1e-9;
LimitRelaxation relax_torque_limits(ForceDistributionProblem& problem, const QpSettings& settings);

FootForces forces_from_vector(const QpVector& x, int num_feet);
// The result for these forces: net wrench and objective evaluated on `problem`.
ForceDistributionResult make_result(const ForceDistributionProblem& problem, const FootForces& forces,
                                    ForceDistributionStatus status, int iterations);
ForceDistributionResult invalid_input_result();
ForceDistributionResult no_stance_result(const ForceDistributionProblem& problem);

}  // namespace pronk::control::detail
