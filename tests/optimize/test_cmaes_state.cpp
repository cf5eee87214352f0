// Cmaes::save / restore: a run interrupted at any point and restored from its JSON text
// continues bit-identically, and a damaged checkpoint gives an error naming the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "optimize/cmaes.h"
#include "optimize/test_functions.h"

namespace {

using namespace pronk::optimize;
using nlohmann::json;

struct Outcome {
  Eigen::VectorXd best_x, mean;
  double best_cost, sigma;
  std::int64_t evaluations;
  int restarts;
  StopReason stop;
};

Outcome finish(Cmaes& es, double (*f)(const Eigen::VectorXd&)) {
  minimize(es, f);
  return {es.best_x(), es.mean(), es.best_cost(), es.sigma(), es.evaluations(), es.restarts(), es.stop_reason()};
}

void expect_identical(const Outcome& a, const Outcome& b) {
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.best_cost, b.best_cost);
  EXPECT_EQ(a.sigma, b.sigma);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.restarts, b.restarts);
  EXPECT_EQ(a.stop, b.stop);
}

// Through text, as a checkpoint file would be.
Cmaes round_trip(const Cmaes& es) { return Cmaes::restore(json::parse(es.save().dump())); }

CmaesProblem boxed_rosenbrock() {
  CmaesProblem p;
  p.x0 = Eigen::VectorXd::Constant(8, 0.1);
  p.lower = Eigen::VectorXd::Constant(8, -2.0);
  p.upper = Eigen::VectorXd::Constant(8, 0.8);  // the optimum x = 1 lies outside
  p.free.assign(8, true);
  p.free[3] = false;
  p.sigma0 = 0.3;
  return p;
}

TEST(CmaesState, RestoredAfterTellFinishesLikeTheUninterruptedRun) {
  CmaesOptions o;
  o.seed = 9;
  o.max_evaluations = 4000;
  o.max_resamples = 2;  // some clipped candidates, so the penalty path is in the state
  Cmaes whole(boxed_rosenbrock(), o);
  const Outcome expected = finish(whole, rosenbrock);

  Cmaes first(boxed_rosenbrock(), o);
  for (int g = 0; g < 137; ++g) {
    const auto& pop = first.ask();
    std::vector<double> costs;
    for (const auto& x : pop) costs.push_back(rosenbrock(x));
    first.tell(costs);
  }
  Cmaes resumed = round_trip(first);
  expect_identical(finish(resumed, rosenbrock), expected);
}

TEST(CmaesState, RestoredBetweenAskAndTellHandsOutTheSamePopulation) {
  CmaesOptions o;
  o.seed = 4;
  o.target_cost = 1e-10;
  CmaesProblem p;
  p.x0 = Eigen::VectorXd::Constant(10, 1.0);
  p.sigma0 = 1.0;
  Cmaes whole(p, o);
  const Outcome expected = finish(whole, ellipsoid);

  Cmaes first(p, o);
  for (int g = 0; g < 50; ++g) {
    const auto& pop = first.ask();
    std::vector<double> costs;
    for (const auto& x : pop) costs.push_back(ellipsoid(x));
    first.tell(costs);
  }
  const std::vector<Eigen::VectorXd> pending = first.ask();
  Cmaes resumed = round_trip(first);
  EXPECT_EQ(resumed.ask(), pending);
  expect_identical(finish(resumed, ellipsoid), expected);
}

TEST(CmaesState, RestoredAfterAnIpopRestartContinuesIdentically) {
  CmaesOptions o;
  o.seed = 2;
  o.max_restarts = 4;
  o.max_evaluations = 20000;
  o.target_cost = 1e-8;
  CmaesProblem p;
  p.x0 = Eigen::VectorXd::Constant(5, 3.0);
  p.sigma0 = 2.0;
  Cmaes whole(p, o);
  const Outcome expected = finish(whole, rastrigin);
  ASSERT_GE(expected.restarts, 2);

  Cmaes first(p, o);
  while (first.restarts() < 1) {
    const auto& pop = first.ask();
    std::vector<double> costs;
    for (const auto& x : pop) costs.push_back(rastrigin(x));
    first.tell(costs);
  }
  Cmaes resumed = round_trip(first);
  EXPECT_EQ(resumed.population_size(), first.population_size());
  expect_identical(finish(resumed, rastrigin), expected);
}

TEST(CmaesState, DamagedCheckpointNamesTheField) {
  Cmaes es(boxed_rosenbrock(), {});
  es.tell(std::vector<double>(es.ask().size(), 1.0));
  const json good = es.save();
  EXPECT_NO_THROW(Cmaes::restore(good));

  auto message = [](const json& j) -> std::string {
    try {
      Cmaes::restore(j);
    } catch (const CmaesError& e) {
      return e.what();
    }
    return "";
  };
  json j = good;
  j["state"].erase("sigma");
  EXPECT_NE(message(j).find("state.sigma is missing"), std::string::npos) << message(j);
  j = good;
  j["state"]["mean"][2] = 0.5;  // a number, not a hex string
  EXPECT_NE(message(j).find("state.mean[2]"), std::string::npos) << message(j);
  j = good;
  j["state"]["C"][0].erase(0);
  EXPECT_NE(message(j).find("state.C[0]"), std::string::npos) << message(j);
  j = good;
  j["state"]["lambda"] = 13;
  EXPECT_NE(message(j).find("state.lambda"), std::string::npos) << message(j);
  j = good;
  j["state"]["stop"] = "tired";
  EXPECT_NE(message(j).find("state.stop"), std::string::npos) << message(j);
  j = good;
  j["version"] = 2;
  EXPECT_NE(message(j).find("version"), std::string::npos) << message(j);
  j = good;
  j["problem"]["x0"][0] = "0x1p+4";  // 16: outside the box [-2, 0.8]
  EXPECT_NE(message(j).find("x0[0]"), std::string::npos) << message(j);
  EXPECT_NE(message(json::array()).find("format"), std::string::npos);
}

}  // namespace
