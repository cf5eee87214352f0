#include "stance_cases.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "control/ipopt_force_solver.h"

namespace pronk::control::test {

void check_against_ipopt(int count, std::uint64_t seed) {
  const model::RobotModel robot = model::RobotModel::load_default();
  const ActiveSetForceSolver active_set;
  const IpoptForceSolver ipopt_pyramid(IpoptSettings{FrictionModel::Pyramid});
  const IpoptForceSolver ipopt_cone(IpoptSettings{FrictionModel::Cone});
  Random rng(seed);
  int torque_limit_active = 0, unmet = 0;
  double worst_relative = 0.0, worst_violation = -1e300, worst_cone = -1e300;
  std::vector<int> changes;
  for (int c = 0; c < count; ++c) {
    SCOPED_TRACE("case " + std::to_string(c) + " of seed " + std::to_string(seed));
    const ForceDistributionProblem p = random_problem(robot, rng);

    const ForceDistributionResult as = active_set.solve(p);
    ASSERT_EQ(as.status, ForceDistributionStatus::Ok) << to_string(as.status);
    ASSERT_TRUE(all_finite(as));
    ASSERT_EQ(as.num_feet, p.num_feet);
    const Violation v = violation(p, as.forces, Friction::Pyramid);
    EXPECT_LE(v.normal, 1e-8);
    EXPECT_LE(v.friction, 1e-8);
    EXPECT_LE(v.torque, 1e-8);
    const double f_as = objective(p, as.forces);
    EXPECT_NEAR(as.objective, f_as, 1e-10 * std::max(1.0, f_as));
    Eigen::Vector3d net_force = Eigen::Vector3d::Zero(), net_torque = Eigen::Vector3d::Zero();
    for (int i = 0; i < p.num_feet; ++i) {
      net_force += as.forces[i];
      net_torque += p.feet[i].r.cross(as.forces[i]);
    }
    EXPECT_LE((as.net_force - net_force).norm(), 1e-9 * (1.0 + net_force.norm()));
    EXPECT_LE((as.net_torque - net_torque).norm(), 1e-9 * (1.0 + net_torque.norm()));
    torque_limit_active += v.torque > -1e-6;
    unmet += (net_force - p.force_desired).norm() > 1.0;

    const ForceDistributionResult ip = ipopt_pyramid.solve(p);
    ASSERT_EQ(ip.status, ForceDistributionStatus::Ok) << to_string(ip.status);
    const double f_ip = objective(p, ip.forces);
    EXPECT_LE(violation(p, ip.forces, Friction::Pyramid).max(), 1e-8);
    EXPECT_NEAR(f_as, f_ip, 1e-6 * std::abs(f_ip)) << p.num_feet << " feet";
    worst_relative = std::max(worst_relative, std::abs(f_as - f_ip) / std::abs(f_ip));
    worst_violation = std::max(worst_violation, v.max());
    changes.push_back(as.iterations);

    const ForceDistributionResult cone = ipopt_cone.solve(p);
    ASSERT_EQ(cone.status, ForceDistributionStatus::Ok) << to_string(cone.status);
    const Violation vc = violation(p, cone.forces, Friction::Cone);
    EXPECT_LE(vc.friction, 1e-8);
    EXPECT_LE(vc.normal, 1e-8);
    EXPECT_LE(vc.torque, 1e-8);
    worst_cone = std::max(worst_cone, vc.friction);
    // The inner pyramid lies inside the cone, so the cone can only do better.
    EXPECT_LE(objective(p, cone.forces), f_ip * (1.0 + 1e-6));
  }
  // The random cases are meant to exercise the torque limits and unreachable wishes; a
  // generator that stopped doing so would make this comparison weak.
  EXPECT_GT(torque_limit_active, count / 10);
  EXPECT_GT(unmet, count / 10);
  std::sort(changes.begin(), changes.end());
  std::printf(
      "%d stances: |f_active_set - f_ipopt| / f_ipopt <= %.2g, active-set constraint violation <= %.2g, "
      "cone violation <= %.2g; torque limits binding in %d, wrench not met (> 1 N) in %d; active-set changes "
      "median %d, max %d\n",
      count, worst_relative, worst_violation, worst_cone, torque_limit_active, unmet,
      changes.empty() ? 0 : changes[changes.size() / 2], changes.empty() ? 0 : changes.back());
}

}  // namespace pronk::control::test
