// The Goldfarb-Idnani solver on its own: on random strictly convex QPs its answer must
// satisfy the KKT conditions (which for a convex QP prove optimality), and the
// degenerate inputs must give their documented status.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "control/active_set_qp.h"
#include "stance_cases.h"

namespace pronk::control {
namespace {

using test::Random;

DenseQp random_feasible_qp(Random& rng, int n, int m) {
  DenseQp qp;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = rng.normal(1.0);
  qp.hessian = M * M.transpose() + 0.05 * Eigen::MatrixXd::Identity(n, n);
  qp.gradient.resize(n);
  for (int i = 0; i < n; ++i) qp.gradient(i) = rng.normal(10.0);
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0(i) = rng.normal(1.0);
  qp.c.resize(m, n);
  qp.d.resize(m);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) qp.c(j, i) = rng.normal(1.0);
    if (j > 0 && rng.chance(0.1)) qp.c.row(j) = -qp.c.row(j - 1);   // opposite pairs: equalities
    qp.c.row(j).normalize();
    // Some rows pass through x0 exactly: degenerate vertices.
    qp.d(j) = qp.c.row(j).dot(x0) - (rng.chance(0.3) ? 0.0 : rng.uniform(0.0, 2.0));
  }
  return qp;
}

void expect_kkt(const DenseQp& qp, const QpSolution& sol) {
  const Eigen::VectorXd x = sol.x;
  const Eigen::VectorXd lambda = sol.multipliers;
  const Eigen::VectorXd stationarity = qp.hessian * x + qp.gradient - qp.c.transpose() * lambda;
  const double scale = 1.0 + qp.gradient.cwiseAbs().maxCoeff() + (lambda.size() > 0 ? lambda.cwiseAbs().maxCoeff() : 0.0);
  EXPECT_LE(stationarity.cwiseAbs().maxCoeff(), 1e-9 * scale);
  const Eigen::VectorXd slack = qp.c * x - qp.d;
  for (int j = 0; j < slack.size(); ++j) {
    EXPECT_GE(slack(j), -1e-9) << "row " << j;
    EXPECT_GE(lambda(j), 0.0) << "row " << j;
    EXPECT_LE(std::abs(lambda(j) * slack(j)), 1e-9 * scale) << "row " << j;
  }
}

TEST(ActiveSetQp, RandomFeasibleProblemsMeetKkt) {
  Random rng(7);
  int with_active = 0;
  for (int c = 0; c < 400; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const int n = rng.integer(1, kQpMaxVariables);
    const int m = rng.integer(0, kQpMaxConstraints);
    const DenseQp qp = random_feasible_qp(rng, n, m);
    const QpSolution sol = solve_dense_qp(qp);
    ASSERT_EQ(sol.status, QpStatus::Optimal);
    ASSERT_EQ(sol.x.size(), n);
    ASSERT_EQ(sol.multipliers.size(), m);
    expect_kkt(qp, sol);
    with_active += sol.active_constraints > 0;
  }
  EXPECT_GT(with_active, 300);   // the constraints did matter
}

TEST(ActiveSetQp, UnconstrainedIsNewtonStep) {
  DenseQp qp;
  qp.hessian = Eigen::Matrix2d{{4.0, 1.0}, {1.0, 3.0}};
  qp.gradient = Eigen::Vector2d(1.0, 2.0);
  qp.c.resize(0, 2);
  qp.d.resize(0);
  const QpSolution sol = solve_dense_qp(qp);
  ASSERT_EQ(sol.status, QpStatus::Optimal);
  const Eigen::Vector2d expected = -Eigen::Matrix2d{{4.0, 1.0}, {1.0, 3.0}}.inverse() * Eigen::Vector2d(1.0, 2.0);
  EXPECT_NEAR((Eigen::Vector2d(sol.x) - expected).norm(), 0.0, 1e-14);
  EXPECT_EQ(sol.iterations, 0);
}

TEST(ActiveSetQp, EqualityFromOppositeRowsAndDuplicates) {
  // min (x-3)^2 + (y+1)^2 with x >= 1, -x >= -1 (so x = 1), y >= 0 given twice.
  DenseQp qp;
  qp.hessian = 2.0 * Eigen::Matrix2d::Identity();
  qp.gradient = Eigen::Vector2d(-6.0, 2.0);
  qp.c = Eigen::Matrix<double, 4, 2>{{1, 0}, {-1, 0}, {0, 1}, {0, 1}};
  qp.d = Eigen::Vector4d(1.0, -1.0, 0.0, 0.0);
  const QpSolution sol = solve_dense_qp(qp);
  ASSERT_EQ(sol.status, QpStatus::Optimal);
  EXPECT_NEAR(sol.x(0), 1.0, 1e-14);
  EXPECT_NEAR(sol.x(1), 0.0, 1e-14);
  expect_kkt(qp, sol);
}

TEST(ActiveSetQp, InfeasibleIsDetected) {
  DenseQp qp;
  qp.hessian = Eigen::Matrix2d::Identity();
  qp.gradient = Eigen::Vector2d(0.0, 0.0);
  qp.c = Eigen::Matrix<double, 3, 2>{{1, 0}, {0, 1}, {-1, -1}};   // x >= 1, y >= 1, x + y <= 1
  qp.d = Eigen::Vector3d(1.0, 1.0, -1.0);
  const QpSolution sol = solve_dense_qp(qp);
  EXPECT_EQ(sol.status, QpStatus::Infeasible);
  EXPECT_TRUE(sol.x.allFinite());
}

TEST(ActiveSetQp, NonConvexAndNonFiniteAreRejected) {
  DenseQp qp;
  qp.hessian = Eigen::Matrix2d{{1.0, 0.0}, {0.0, -1.0}};
  qp.gradient = Eigen::Vector2d::Zero();
  qp.c.resize(0, 2);
  qp.d.resize(0);
  EXPECT_EQ(solve_dense_qp(qp).status, QpStatus::NotConvex);

  qp.hessian = Eigen::Matrix2d::Identity();
  qp.gradient(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solve_dense_qp(qp).status, QpStatus::InvalidInput);

  qp.gradient = Eigen::Vector3d::Zero();   // size mismatch
  EXPECT_EQ(solve_dense_qp(qp).status, QpStatus::InvalidInput);
}

TEST(ActiveSetQp, IterationLimitIsReported) {
  Random rng(11);
  const DenseQp qp = random_feasible_qp(rng, 12, 48);
  const QpSolution full = solve_dense_qp(qp);
  ASSERT_EQ(full.status, QpStatus::Optimal);
  ASSERT_GT(full.iterations, 1);
  QpSettings settings;
  settings.max_iterations = full.iterations - 1;
  const QpSolution cut = solve_dense_qp(qp, settings);
  EXPECT_EQ(cut.status, QpStatus::IterationLimit);
  EXPECT_TRUE(cut.x.allFinite());
}

}  // namespace
}  // namespace pronk::control
