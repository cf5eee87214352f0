// Force distribution (eq. 1-2): behaviour on stances where the answer is known, the
// documented degenerate cases for both solvers, and a short version of the random
// comparison with Ipopt (the 1000-case one is test_force_distribution_ipopt).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/force_distribution.h"
#include "control/ipopt_force_solver.h"
#include "stance_cases.h"

namespace pronk::control {
namespace {

using test::Friction;
using test::violation;

constexpr double kWeight = 26.8 * 9.81;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Feet straight under StarlETH's hips, 0.4 m down.
ForceDistributionProblem standing(int feet = 4) {
  ForceDistributionProblem p;
  const double x[4] = {0.2525, 0.2525, -0.2525, -0.2525}, y[4] = {0.185, -0.185, 0.185, -0.185};
  for (int i = 0; i < feet; ++i) {
    StanceFoot f;
    f.r = Vec3(x[i], y[i], -0.4);
    p.add_foot(f);
  }
  p.force_desired = Vec3(0.0, 0.0, kWeight);
  return p;
}

std::vector<std::unique_ptr<ForceDistributionSolver>> all_solvers() {
  std::vector<std::unique_ptr<ForceDistributionSolver>> s;
  s.push_back(make_force_solver(ForceSolverKind::ActiveSet));
  s.push_back(make_force_solver(ForceSolverKind::IpoptPyramid));
  s.push_back(make_force_solver(ForceSolverKind::IpoptCone));
  return s;
}

TEST(ForceDistribution, StandingShareTheWeightEqually) {
  const ForceDistributionResult r = ActiveSetForceSolver().solve(standing());
  ASSERT_TRUE(r.ok());
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(r.forces[i].z(), kWeight / 4.0, 1e-3);
    EXPECT_NEAR(r.forces[i].head<2>().norm(), 0.0, 1e-6);
  }
  EXPECT_NEAR((r.net_force - Vec3(0, 0, kWeight)).norm(), 0.0, 1e-2);
  EXPECT_NEAR(r.net_torque.norm(), 0.0, 1e-6);
}

TEST(ForceDistribution, PullingDownLeavesEveryFootAtMinimumNormalForce) {
  ForceDistributionProblem p = standing();
  p.force_desired = Vec3(0.0, 0.0, -100.0);
  p.feet[2].f_min = 7.0;
  const ForceDistributionResult r = ActiveSetForceSolver().solve(p);
  ASSERT_TRUE(r.ok());
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.forces[i].z(), p.feet[i].f_min, 1e-9);
}

TEST(ForceDistribution, FrictionPyramidLimitsTheTangentialForce) {
  // One foot asked for a large sideways push: the force sits on the inner pyramid's
  // faces |F_x|, |F_y| <= mu/sqrt(2) F_z, not on the cone.
  ForceDistributionProblem p = standing(1);
  p.feet[0].r = Vec3(0, 0, -0.4);
  p.s_diag = (Vec6() << 1, 1, 1, 0, 0, 0).finished();
  p.force_desired = Vec3(300.0, 300.0, 100.0);
  const ForceDistributionResult r = ActiveSetForceSolver().solve(p);
  ASSERT_TRUE(r.ok());
  const Vec3 f = r.forces[0];
  EXPECT_NEAR(f.x(), 0.7 / std::sqrt(2.0) * f.z(), 1e-9);
  EXPECT_NEAR(f.y(), 0.7 / std::sqrt(2.0) * f.z(), 1e-9);

  p.feet[0].mu = 0.0;   // no friction: purely normal forces
  const ForceDistributionResult frictionless = ActiveSetForceSolver().solve(p);
  ASSERT_TRUE(frictionless.ok());
  EXPECT_NEAR(frictionless.forces[0].head<2>().norm(), 0.0, 1e-9);

  // The exact cone allows |F_t| = mu F_n in the diagonal direction.
  p.feet[0].mu = 0.7;
  const ForceDistributionResult cone = IpoptForceSolver({FrictionModel::Cone}).solve(p);
  ASSERT_TRUE(cone.ok());
  EXPECT_NEAR(cone.forces[0].head<2>().norm(), 0.7 * cone.forces[0].z(), 1e-6);
}

TEST(ForceDistribution, TiltedGroundUsesItsNormal) {
  ForceDistributionProblem p = standing(1);
  p.feet[0].normal = Vec3(std::sin(0.3), 0.0, std::cos(0.3)) * 2.0;
  p.feet[0].r = -0.4 * p.feet[0].normal.normalized();
  // Pulling straight off the slope: the closest admissible force is F_min along the
  // slope's normal (the pyramid is symmetric about it).
  p.force_desired = -50.0 * p.feet[0].normal.normalized();
  const ForceDistributionResult r = ActiveSetForceSolver().solve(p);
  ASSERT_TRUE(r.ok());
  EXPECT_LE((r.forces[0] - 2.0 * p.feet[0].normal.normalized()).norm(), 1e-9);
}

TEST(ForceDistribution, TorqueLimitsBoundTheJointTorques) {
  // A leg whose Jacobian maps a vertical force to HFE torque 0.3 Nm/N: 20 Nm caps the
  // normal force at 66.7 N even though more is asked for.
  ForceDistributionProblem p = standing(1);
  p.feet[0].r = Vec3(0, 0, -0.4);
  TorqueLimits t;
  t.jacobian << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.3, 0.0;   // d z / d q_HFE = -0.3 m
  t.tau_min = Vec3(-20, -20, -20);
  t.tau_max = Vec3(20, 20, 20);
  p.feet[0].torque_limits = t;
  p.force_desired = Vec3(0, 0, 200.0);
  const ForceDistributionResult r = ActiveSetForceSolver().solve(p);
  ASSERT_TRUE(r.ok());
  // tau_HFE = -J^T F = 0.3 F_z <= 20.
  EXPECT_NEAR(r.forces[0].z(), 20.0 / 0.3, 1e-8);

  p.feet[0].torque_limits->tau_offset = Vec3(0, 5.0, 0);   // gravity compensation takes 5 Nm of it
  const ForceDistributionResult offset = ActiveSetForceSolver().solve(p);
  ASSERT_TRUE(offset.ok());
  EXPECT_NEAR(offset.forces[0].z(), 15.0 / 0.3, 1e-8);
}

TEST(ForceDistribution, NoStanceLegs) {
  ForceDistributionProblem p;
  p.force_desired = Vec3(1, 2, 3);
  p.torque_desired = Vec3(0.5, 0, 0);
  for (const auto& solver : all_solvers()) {
    const ForceDistributionResult r = solver->solve(p);
    EXPECT_EQ(r.status, ForceDistributionStatus::NoStanceLegs) << solver->name();
    EXPECT_EQ(r.num_feet, 0);
    EXPECT_TRUE(test::all_finite(r));
    for (const Vec3& f : r.forces) EXPECT_EQ(f, Vec3::Zero());
    EXPECT_EQ(r.net_force, Vec3::Zero());
    EXPECT_NEAR(r.objective, 1 + 4 + 9 + 20 * 0.25, 1e-12);   // b^T S b
  }
}

TEST(ForceDistribution, InvalidInputGivesZeroForces) {
  std::vector<std::pair<const char*, ForceDistributionProblem>> bad;
  auto add = [&](const char* what, auto change) {
    ForceDistributionProblem p = standing(2);
    change(p);
    bad.emplace_back(what, p);
  };
  add("NaN desired force", [](auto& p) { p.force_desired.x() = kNaN; });
  add("inf desired torque", [](auto& p) { p.torque_desired.z() = kInf; });
  add("inf foot position", [](auto& p) { p.feet[1].r.y() = -kInf; });
  add("zero normal", [](auto& p) { p.feet[0].normal.setZero(); });
  add("NaN normal", [](auto& p) { p.feet[0].normal.x() = kNaN; });
  add("negative mu", [](auto& p) { p.feet[0].mu = -0.1; });
  add("NaN mu", [](auto& p) { p.feet[0].mu = kNaN; });
  add("negative F_min", [](auto& p) { p.feet[1].f_min = -1.0; });
  add("negative S", [](auto& p) { p.s_diag(4) = -1.0; });
  add("zero W", [](auto& p) { p.w_diag(0) = 0.0; });
  add("too many feet", [](auto& p) { p.num_feet = 5; });
  add("negative feet", [](auto& p) { p.num_feet = -1; });
  auto limits = [](auto& p) -> TorqueLimits& {
    p.feet[0].torque_limits = TorqueLimits{};
    p.feet[0].torque_limits->jacobian = Mat3::Identity() * 0.3;
    return *p.feet[0].torque_limits;
  };
  add("inverted torque limits", [&](auto& p) { limits(p).tau_min(1) = 25.0; });
  add("tau_min = +inf", [&](auto& p) { limits(p).tau_min(0) = kInf; });
  add("tau_max = -inf", [&](auto& p) { limits(p).tau_max(2) = -kInf; });
  add("NaN tau_max", [&](auto& p) { limits(p).tau_max(2) = kNaN; });
  add("NaN Jacobian", [&](auto& p) { limits(p).jacobian(1, 1) = kNaN; });
  add("inf offset", [&](auto& p) { limits(p).tau_offset(1) = kInf; });

  for (const auto& solver : all_solvers()) {
    for (const auto& [what, p] : bad) {
      const ForceDistributionResult r = solver->solve(p);
      EXPECT_EQ(r.status, ForceDistributionStatus::InvalidInput) << what << ", " << solver->name();
      EXPECT_TRUE(test::all_finite(r)) << what;
      for (const Vec3& f : r.forces) EXPECT_EQ(f, Vec3::Zero()) << what;
      EXPECT_EQ(r.objective, 0.0) << what;
    }
  }
  // Open sides are fine: -inf below, +inf above.
  ForceDistributionProblem open = standing(2);
  limits(open).tau_min(2) = -kInf;
  open.feet[0].torque_limits->tau_max(1) = kInf;
  EXPECT_TRUE(ActiveSetForceSolver().solve(open).ok());
}

// Squared torque-limit excess of one foot [Nm^2].
double squared_excess(const StanceFoot& foot, const Vec3& force) {
  const TorqueLimits& t = *foot.torque_limits;
  const Vec3 tau = -t.jacobian.transpose() * force + t.tau_offset;
  double e = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double over = std::max({0.0, tau(j) - t.tau_max(j), t.tau_min(j) - tau(j)});
    e += over * over;
  }
  return e;
}

TEST(ForceDistribution, InfeasibleTorqueLimitsGiveLeastViolatingForces) {
  const model::RobotModel robot = model::RobotModel::load_default();
  test::Random rng(5);
  ForceDistributionProblem p;
  for (int leg = 0; leg < 4; ++leg) {
    const model::LegJoints q = test::random_stance_joints(robot, leg, rng);
    StanceFoot f;
    f.r = robot.foot_position(leg, q);
    TorqueLimits t;
    t.jacobian = robot.foot_jacobian(leg, q);
    f.torque_limits = t;
    p.add_foot(f);
  }
  p.force_desired = Vec3(20.0, 0.0, kWeight);
  p.torque_desired = Vec3(1.0, -2.0, 0.5);
  // LF cannot hold even its minimum normal force within +-0.05 Nm; RH's knee carries a
  // gravity torque beyond its limit that no contact force can cancel (zero column).
  p.feet[0].f_min = 30.0;
  p.feet[0].torque_limits->tau_min = Vec3::Constant(-0.05);
  p.feet[0].torque_limits->tau_max = Vec3::Constant(0.05);
  p.feet[3].torque_limits->jacobian.col(2).setZero();
  p.feet[3].torque_limits->tau_offset(2) = 25.0;

  const ForceDistributionResult as = ActiveSetForceSolver().solve(p);
  const ForceDistributionResult ip = IpoptForceSolver({FrictionModel::Pyramid}).solve(p);
  const ForceDistributionResult cone = IpoptForceSolver({FrictionModel::Cone}).solve(p);
  for (const ForceDistributionResult* r : {&as, &ip}) {
    EXPECT_EQ(r->status, ForceDistributionStatus::InfeasibleLeastViolation) << to_string(r->status);
    ASSERT_TRUE(test::all_finite(*r));
    const test::Violation v = violation(p, r->forces, Friction::Pyramid);
    EXPECT_LE(v.normal, 1e-8);     // friction and F_min always hold
    EXPECT_LE(v.friction, 1e-8);
    // Feasible feet keep their limits.
    ForceDistributionProblem feasible_feet = p;
    feasible_feet.feet[0].torque_limits.reset();
    feasible_feet.feet[3].torque_limits.reset();
    EXPECT_LE(violation(feasible_feet, r->forces, Friction::Pyramid).torque, 1e-8);
    // The infeasible feet violate no more than their simplest candidate, F_min n.
    for (int i : {0, 3})
      EXPECT_LE(squared_excess(p.feet[i], r->forces[i]), squared_excess(p.feet[i], p.feet[i].f_min * Vec3::UnitZ()) + 1e-9);
    EXPECT_GT(squared_excess(p.feet[0], r->forces[0]), 1.0);
  }
  EXPECT_NEAR(test::objective(p, as.forces), test::objective(p, ip.forces), 1e-6 * test::objective(p, ip.forces));
  EXPECT_EQ(cone.status, ForceDistributionStatus::InfeasibleLeastViolation);
  EXPECT_TRUE(test::all_finite(cone));
  EXPECT_LE(violation(p, cone.forces, Friction::Cone).friction, 1e-8);
}

TEST(ForceDistribution, SameInputSameOutput) {
  const model::RobotModel robot = model::RobotModel::load_default();
  test::Random rng(3);
  for (int c = 0; c < 20; ++c) {
    const ForceDistributionProblem p = test::random_problem(robot, rng);
    const ForceDistributionResult a = ActiveSetForceSolver().solve(p), b = ActiveSetForceSolver().solve(p);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(a.forces[i], b.forces[i]);
    EXPECT_EQ(a.iterations, b.iterations);
  }
}

TEST(ForceDistribution, AddFootRefusesAFifthFoot) {
  ForceDistributionProblem p = standing(4);
  EXPECT_EQ(p.add_foot(StanceFoot{}), -1);
  EXPECT_EQ(p.num_feet, 4);
}

TEST(ForceDistribution, MatchesIpoptOnRandomStances) { test::check_against_ipopt(50, 1); }

}  // namespace
}  // namespace pronk::control
