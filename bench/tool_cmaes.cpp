// `pronk_bench cmaes`: how many evaluations the CMA-ES needs to reach a target on a
// standard test function, per seed and as a median, to compare with Hansen's reference
// implementation (the bands in tests/optimize/test_cmaes_convergence.cpp).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "optimize/cmaes.h"
#include "optimize/test_functions.h"
#include "tools.h"

namespace pronk::bench {
namespace {

struct SeedRun {
  std::uint64_t seed;
  std::int64_t evaluations;
  optimize::StopReason stop;
  double best_cost;
  int restarts;
};

std::optional<double> median_of(std::vector<std::int64_t> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? static_cast<double>(v[n / 2]) : 0.5 * static_cast<double>(v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int run_cmaes_tool(int argc, char** argv) {
  CLI::App app{
      "Evaluations the CMA-ES needs to reach f < target on a test function (no box), per seed 1..K,\n"
      "and their median over the successful seeds. Defaults: x0 = 1, sigma0 = 1 (Rosenbrock: x0 = 0.1,\n"
      "sigma0 = 0.3; Rastrigin: x0 = 3, sigma0 = 2), lambda = 4 + floor(3 ln N), budget 1000 (N + 5)^2.",
      "pronk_bench cmaes"};
  std::string function_name;
  int dim = 10;
  int seeds = 15;
  std::optional<double> sigma0, x0;
  double target = 1e-10;
  std::int64_t max_evaluations = 0;
  int restarts = 0;
  int population = 0;
  bool json = false;
  app.add_option("--function", function_name, "sphere | ellipsoid | rosenbrock | rastrigin")
      ->required()
      ->check(CLI::IsMember({"sphere", "ellipsoid", "rosenbrock", "rastrigin"}));
  app.add_option("--dim", dim, "dimension N")->check(CLI::Range(1, 1000));
  app.add_option("--seeds", seeds, "number of seeds K (runs use seeds 1..K)")->check(CLI::Range(1, 100000));
  app.add_option("--sigma0", sigma0, "initial step size")->check(CLI::PositiveNumber);
  app.add_option("--x0", x0, "every coordinate of the start point");
  app.add_option("--target", target, "success: best cost below this");
  app.add_option("--max-evals", max_evaluations, "budget per seed, across restarts (default 1000 (N + 5)^2)")
      ->check(CLI::PositiveNumber);
  app.add_option("--restarts", restarts, "IPOP restarts (population doubled each time)")->check(CLI::Range(0, 30));
  app.add_option("--population", population, "lambda of the first run (default 4 + floor(3 ln N))")
      ->check(CLI::Range(2, 100000));
  app.add_flag("--json", json, "print JSON: per_seed (evaluations, null for a failed seed), median, ...");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (x0 && !std::isfinite(*x0)) {
    std::fprintf(stderr, "pronk_bench cmaes: --x0 must be a finite number\n");
    return 2;
  }

  const optimize::TestFunction f = *optimize::parse_test_function(function_name);
  const bool rosenbrock = f == optimize::TestFunction::rosenbrock;
  const bool rastrigin = f == optimize::TestFunction::rastrigin;
  const double start = x0.value_or(rosenbrock ? 0.1 : rastrigin ? 3.0 : 1.0);
  const double step = sigma0.value_or(rosenbrock ? 0.3 : rastrigin ? 2.0 : 1.0);
  if (max_evaluations == 0) max_evaluations = 1000 * static_cast<std::int64_t>(dim + 5) * (dim + 5);

  std::vector<SeedRun> runs;
  int lambda = 0;
  try {
    for (int s = 1; s <= seeds; ++s) {
      optimize::CmaesProblem p;
      p.x0 = Eigen::VectorXd::Constant(dim, start);
      p.sigma0 = step;
      optimize::CmaesOptions o;
      o.seed = static_cast<std::uint64_t>(s);
      o.target_cost = target;
      o.max_evaluations = max_evaluations;
      o.max_restarts = restarts;
      o.population = population;
      optimize::Cmaes es(p, o);
      if (s == 1) lambda = es.population_size();
      optimize::minimize(es, [f](const Eigen::VectorXd& x) { return optimize::evaluate(f, x); });
      runs.push_back({o.seed, es.evaluations(), es.stop_reason(), es.best_cost(), es.restarts()});
    }
  } catch (const optimize::CmaesError& e) {
    std::fprintf(stderr, "pronk_bench cmaes: %s\n", e.what());
    return 1;
  }

  std::vector<std::int64_t> successful;
  for (const auto& r : runs)
    if (r.stop == optimize::StopReason::target) successful.push_back(r.evaluations);
  const std::optional<double> median = median_of(successful);

  if (json) {
    nlohmann::json j;
    j["function"] = function_name;
    j["dim"] = dim;
    j["x0"] = start;
    j["sigma0"] = step;
    j["target"] = target;
    j["population"] = lambda;
    j["max_evaluations"] = max_evaluations;
    j["restarts_allowed"] = restarts;
    j["seeds"] = seeds;
    j["per_seed"] = nlohmann::json::array();
    j["runs"] = nlohmann::json::array();
    for (const auto& r : runs) {
      const bool ok = r.stop == optimize::StopReason::target;
      j["per_seed"].push_back(ok ? nlohmann::json(r.evaluations) : nlohmann::json(nullptr));
      j["runs"].push_back({{"seed", r.seed},
                           {"evaluations", r.evaluations},
                           {"stop", optimize::to_string(r.stop)},
                           {"best_cost", r.best_cost},
                           {"restarts", r.restarts}});
    }
    j["successes"] = successful.size();
    j["median"] = median ? nlohmann::json(*median) : nlohmann::json(nullptr);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("cmaes on %s, N = %d, lambda = %d, x0 = %g, sigma0 = %g, target f < %g, budget %lld, restarts %d\n",
              function_name.c_str(), dim, lambda, start, step, target, static_cast<long long>(max_evaluations),
              restarts);
  std::printf("%6s %12s %10s %12s %9s\n", "seed", "evaluations", "stop", "best cost", "restarts");
  for (const auto& r : runs)
    std::printf("%6llu %12lld %10s %12.3g %9d\n", static_cast<unsigned long long>(r.seed),
                static_cast<long long>(r.evaluations), optimize::to_string(r.stop), r.best_cost, r.restarts);
  std::printf("successes %zu/%d", successful.size(), seeds);
  if (median)
    std::printf(", median %.1f evaluations to f < %g\n", *median, target);
  else
    std::printf(", no seed reached f < %g\n", target);
  return 0;
}

}  // namespace pronk::bench
