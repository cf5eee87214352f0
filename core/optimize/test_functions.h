#pragma once
// Standard CMA-ES test functions (Hansen's benchmarks), minimum 0: used by the CMA-ES
// tests and by `pronk_bench cmaes` to check the optimizer against the reference
// implementation's evaluation counts.
#include <Eigen/Core>

#include <optional>
#include <string_view>

namespace pronk::optimize {

enum class TestFunction { sphere, ellipsoid, rosenbrock, rastrigin };

// sum x_i^2
double sphere(const Eigen::VectorXd& x);
// sum 1e6^((i-1)/(N-1)) x_i^2: condition number 1e6, axis-parallel
double ellipsoid(const Eigen::VectorXd& x);
// sum_{i<N} 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2, minimum at x = 1
double rosenbrock(const Eigen::VectorXd& x);
// 10 N + sum x_i^2 - 10 cos(2 pi x_i): about 10^N local minima
double rastrigin(const Eigen::VectorXd& x);

double evaluate(TestFunction f, const Eigen::VectorXd& x);
const char* to_string(TestFunction f);
std::optional<TestFunction> parse_test_function(std::string_view name);

}  // namespace pronk::optimize
