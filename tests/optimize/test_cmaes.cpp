// CMA-ES ask/tell contract, bounds and fixed parameters, termination and IPOP restarts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "optimize/cmaes.h"
#include "random/random.h"
#include "optimize/test_functions.h"

namespace {

using namespace pronk::optimize;

CmaesProblem unbounded(int n, double x0, double sigma0) {
  CmaesProblem p;
  p.x0 = Eigen::VectorXd::Constant(n, x0);
  p.sigma0 = sigma0;
  return p;
}

TEST(Cmaes, DefaultPopulationIsHansens) {
  for (auto [n, lambda] : {std::pair{1, 4}, {2, 6}, {10, 10}, {18, 12}, {100, 17}}) {
    Cmaes es(unbounded(n, 1.0, 1.0), {});
    EXPECT_EQ(es.dimension(), n);
    EXPECT_EQ(es.population_size(), lambda) << "N = " << n;
    EXPECT_EQ(es.ask().size(), static_cast<std::size_t>(lambda));
  }
}

TEST(Cmaes, SameSeedSameRunOtherSeedOtherRun) {
  auto run = [](std::uint64_t seed) {
    CmaesOptions o;
    o.seed = seed;
    o.max_evaluations = 600;
    Cmaes es(unbounded(6, 1.0, 0.5), o);
    std::vector<Eigen::VectorXd> seen;
    while (!es.stopped()) {
      const auto& pop = es.ask();
      std::vector<double> costs;
      for (const auto& x : pop) {
        seen.push_back(x);
        costs.push_back(rosenbrock(x));
      }
      es.tell(costs);
    }
    return seen;
  };
  const auto a = run(3), b = run(3), c = run(4);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "candidate " << i;
  EXPECT_NE(a[0], c[0]);
}

TEST(Cmaes, AskTwiceHandsOutTheSamePopulation) {
  Cmaes es(unbounded(4, 1.0, 1.0), {});
  const std::vector<Eigen::VectorXd> first = es.ask();
  EXPECT_EQ(es.ask(), first);
  es.tell(std::vector<double>(first.size(), 1.0));
  EXPECT_NE(es.ask()[0], first[0]);
}

TEST(Cmaes, TiesAndNaNRankByIndexAndLast) {
  // A NaN cost must neither become the best nor poison the distribution.
  Cmaes es(unbounded(3, 0.0, 1.0), {});
  const auto& pop = es.ask();
  std::vector<double> costs(pop.size(), 5.0);
  costs[0] = std::numeric_limits<double>::quiet_NaN();
  costs[2] = 1.0;
  const Eigen::VectorXd expected_best = pop[2];
  es.tell(costs);
  EXPECT_EQ(es.best_cost(), 1.0);
  EXPECT_EQ(es.best_x(), expected_best);
  EXPECT_TRUE(es.mean().allFinite());
  EXPECT_TRUE(std::isfinite(es.sigma()));
}

// Sphere around a point outside the box in some coordinates: the optimum is on the
// boundary, so many samples leave the box. Widely different box widths check the
// normalisation; two coordinates are fixed, one by mask and one by lower == upper.
struct BoxedRun {
  CmaesProblem problem;
  Eigen::VectorXd target;
};

BoxedRun boxed_problem() {
  BoxedRun r;
  r.problem.x0 = (Eigen::VectorXd(6) << 0.5, 500.0, 0.0005, 3.0, -2.0, 0.2).finished();
  r.problem.lower = (Eigen::VectorXd(6) << 0.0, 0.0, 0.0, 3.0, -5.0, -1.0).finished();
  r.problem.upper = (Eigen::VectorXd(6) << 1.0, 1000.0, 0.001, 3.0, 5.0, 1.0).finished();
  r.problem.free = {true, true, true, true, false, true};
  r.problem.sigma0 = 0.3;
  // Optimum: x0 = 1 (on the upper bound), x1 = 250, x2 = 0 (on the lower bound), x5 = 1.
  r.target = (Eigen::VectorXd(6) << 2.0, 250.0, -0.004, 0.0, 0.0, 1.0).finished();
  return r;
}

double boxed_cost(const BoxedRun& r, const Eigen::VectorXd& x) {
  const Eigen::VectorXd width = r.problem.upper - r.problem.lower;
  double f = 0.0;
  for (int i : {0, 1, 2, 5}) f += std::pow((x[i] - r.target[i]) / width[i], 2);
  return f;
}

void check_boxed_run(int max_resamples, bool expect_penalties) {
  const BoxedRun r = boxed_problem();
  CmaesOptions o;
  o.seed = 11;
  o.max_evaluations = 3000;
  o.max_resamples = max_resamples;
  Cmaes es(r.problem, o);
  EXPECT_EQ(es.dimension(), 4);
  bool penalised = false;
  long evaluated = 0;
  while (!es.stopped()) {
    const auto& pop = es.ask();
    std::vector<double> costs;
    for (const auto& x : pop) {
      ++evaluated;
      for (int i = 0; i < 6; ++i) {
        EXPECT_GE(x[i], r.problem.lower[i]) << "coordinate " << i;
        EXPECT_LE(x[i], r.problem.upper[i]) << "coordinate " << i;
      }
      EXPECT_EQ(x[3], 3.0);   // lower == upper
      EXPECT_EQ(x[4], -2.0);  // free = false: exactly x0
      costs.push_back(boxed_cost(r, x));
    }
    es.tell(costs);
    for (double p : es.last_penalties()) {
      EXPECT_GE(p, 0.0);
      penalised = penalised || p > 0.0;
    }
  }
  EXPECT_EQ(evaluated, es.evaluations());
  EXPECT_EQ(penalised, expect_penalties);
  const Eigen::VectorXd& best = es.best_x();
  EXPECT_EQ(best[3], 3.0);
  EXPECT_EQ(best[4], -2.0);
  EXPECT_NEAR(best[0], 1.0, 1e-4);
  EXPECT_NEAR(best[1], 250.0, 1e-1);
  EXPECT_NEAR(best[2], 0.0, 1e-7);
  EXPECT_NEAR(best[5], 1.0, 1e-4);
}

TEST(Cmaes, RejectionSamplingKeepsCandidatesInTheBoxAndFixedUnchanged) { check_boxed_run(100, false); }

TEST(Cmaes, WithoutResamplingClippedCandidatesArePenalised) { check_boxed_run(0, true); }

TEST(Cmaes, BudgetIsNeverExceeded) {
  CmaesOptions o;
  o.max_evaluations = 1005;
  Cmaes es(unbounded(10, 1.0, 1.0), o);  // lambda 10
  minimize(es, rosenbrock);
  EXPECT_EQ(es.stop_reason(), StopReason::budget);
  EXPECT_EQ(es.evaluations(), 1000);
  EXPECT_STREQ(to_string(es.stop_reason()), "budget");
}

TEST(Cmaes, TargetStopsAtTheFirstGenerationBelowIt) {
  CmaesOptions o;
  o.target_cost = 1e-6;
  Cmaes es(unbounded(5, 1.0, 1.0), o);
  double previous_best = std::numeric_limits<double>::infinity();
  while (!es.stopped()) {
    previous_best = es.best_cost();
    const auto& pop = es.ask();
    std::vector<double> costs;
    for (const auto& x : pop) costs.push_back(sphere(x));
    es.tell(costs);
  }
  EXPECT_EQ(es.stop_reason(), StopReason::target);
  EXPECT_LT(es.best_cost(), 1e-6);
  EXPECT_GE(previous_best, 1e-6);
  EXPECT_EQ(sphere(es.best_x()), es.best_cost());
}

TEST(Cmaes, FlatCostStopsOnTolFun) {
  Cmaes es(unbounded(4, 0.0, 1.0), {});
  minimize(es, [](const Eigen::VectorXd&) { return 2.5; });
  EXPECT_EQ(es.stop_reason(), StopReason::tol_fun);
  // 10 + ceil(30 N / lambda) = 10 + ceil(120 / 8) = 25 generations of history.
  EXPECT_EQ(es.generation(), 25);
}

TEST(Cmaes, ConvergedStepStopsOnTolX) {
  CmaesOptions o;
  o.tol_fun = 0.0;
  o.tol_x = 1e-9;
  Cmaes es(unbounded(3, 1.0, 1.0), o);
  minimize(es, sphere);
  EXPECT_EQ(es.stop_reason(), StopReason::tol_x);
  EXPECT_LT(es.standard_deviations().maxCoeff(), 1e-9);
  EXPECT_LT(es.best_x().norm(), 1e-7);
}

TEST(Cmaes, PureNoiseStopsOnStagnation) {
  pronk::random::Random noise(5);
  CmaesOptions o;
  o.max_evaluations = 200000;
  Cmaes es(unbounded(4, 0.0, 1.0), o);
  minimize(es, [&](const Eigen::VectorXd&) { return noise.uniform(); });
  EXPECT_EQ(es.stop_reason(), StopReason::stagnation);
  EXPECT_GE(es.generation(), 120 + 15);  // the window needs 120 + 30 N / lambda generations
}

TEST(Cmaes, IpopDoublesThePopulationWithinOneBudget) {
  CmaesOptions o;
  o.seed = 2;
  o.max_restarts = 6;
  o.max_evaluations = 40000;
  o.target_cost = 1e-8;
  Cmaes es(unbounded(5, 3.0, 2.0), o);
  const int first = es.population_size();
  int last_restarts = 0;
  while (!es.stopped()) {
    const auto& pop = es.ask();
    std::vector<double> costs;
    for (const auto& x : pop) costs.push_back(rastrigin(x));
    es.tell(costs);
    EXPECT_GE(es.restarts(), last_restarts);
    last_restarts = es.restarts();
    EXPECT_EQ(es.population_size(), first << es.restarts());
    EXPECT_LE(es.evaluations(), o.max_evaluations);
  }
  EXPECT_GE(es.restarts(), 1);
  EXPECT_LE(es.restarts(), 6);
  // With restarts, the multimodal Rastrigin is solved within the one shared budget.
  EXPECT_EQ(es.stop_reason(), StopReason::target);
}

TEST(Cmaes, BadInputGivesOneClearError) {
  auto message = [](CmaesProblem p, CmaesOptions o = {}) -> std::string {
    try {
      Cmaes es(std::move(p), o);
    } catch (const CmaesError& e) {
      return e.what();
    }
    return "";
  };
  CmaesProblem p = unbounded(2, 0.5, 0.3);
  p.lower = Eigen::VectorXd::Zero(2);
  p.upper = Eigen::VectorXd::Ones(2);
  CmaesProblem q = p;
  q.x0[1] = 2.0;
  EXPECT_NE(message(q).find("x0[1]"), std::string::npos) << message(q);
  q = p;
  q.upper[0] = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(q).find("one-sided"), std::string::npos) << message(q);
  q = p;
  q.free = {false, false};
  EXPECT_NE(message(q).find("no free parameter"), std::string::npos) << message(q);
  q = p;
  q.sigma0 = 0.0;
  EXPECT_NE(message(q).find("sigma0"), std::string::npos) << message(q);
  q = p;
  q.lower.resize(3);
  EXPECT_NE(message(q).find("lower and upper"), std::string::npos) << message(q);
  CmaesOptions o;
  o.population = 1;
  EXPECT_NE(message(p, o).find("population"), std::string::npos);
  EXPECT_EQ(message(p), "");

  Cmaes es(p, {});
  EXPECT_THROW(es.tell(std::vector<double>(6, 0.0)), CmaesError);  // before ask()
  es.ask();
  EXPECT_THROW(es.tell(std::vector<double>(5, 0.0)), CmaesError);  // lambda is 6
  CmaesOptions tiny;
  tiny.max_evaluations = 3;  // less than one generation
  Cmaes none(p, tiny);
  EXPECT_TRUE(none.stopped());
  EXPECT_THROW(none.ask(), CmaesError);
}

}  // namespace
