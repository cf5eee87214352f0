// The CMA-ES must match Hansen's reference implementation on the standard functions:
// median evaluations to reach f < 1e-10 over 15 seeds in 10-D, within the bands the
// reference gives (lambda = 10, no restarts). A median outside a band means the
// algorithm differs from the reference (a constant, the weights, h_sigma, ...).
// Start points: sphere and ellipsoid x0 = 1, sigma0 = 1 (Hansen's customary choice);
// Rosenbrock x0 = 0.1, sigma0 = 0.3.
#include <gtest/gtest.h>

#include <algorithm>

#include "optimize/cmaes.h"
#include "optimize/test_functions.h"

namespace {

using namespace pronk::optimize;

struct Runs {
  std::vector<std::int64_t> successful;  // evaluations of the runs that reached 1e-10
  double median = 0;
};

Runs run_seeds(TestFunction f, double x0, double sigma0) {
  Runs r;
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    CmaesProblem p;
    p.x0 = Eigen::VectorXd::Constant(10, x0);
    p.sigma0 = sigma0;
    CmaesOptions o;
    o.seed = seed;
    o.target_cost = 1e-10;
    o.max_evaluations = 50000;
    Cmaes es(p, o);
    minimize(es, [f](const Eigen::VectorXd& x) { return evaluate(f, x); });
    if (es.stop_reason() == StopReason::target) r.successful.push_back(es.evaluations());
  }
  auto v = r.successful;
  std::sort(v.begin(), v.end());
  if (!v.empty()) r.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  return r;
}

TEST(CmaesConvergence, Sphere10D) {
  const Runs r = run_seeds(TestFunction::sphere, 1.0, 1.0);
  EXPECT_EQ(r.successful.size(), 15u);
  EXPECT_GE(r.median, 1500);
  EXPECT_LE(r.median, 2000);
}

TEST(CmaesConvergence, Rosenbrock10D) {
  const Runs r = run_seeds(TestFunction::rosenbrock, 0.1, 0.3);
  EXPECT_GE(r.successful.size(), 14u);  // >= 90 % of 15
  EXPECT_GE(r.median, 5000);
  EXPECT_LE(r.median, 7500);
}

TEST(CmaesConvergence, Ellipsoid10D) {
  const Runs r = run_seeds(TestFunction::ellipsoid, 1.0, 1.0);
  EXPECT_EQ(r.successful.size(), 15u);
  EXPECT_GE(r.median, 5500);
  EXPECT_LE(r.median, 7000);
}

}  // namespace
