#include "optimize/test_functions.h"

#include <cmath>
#include <numbers>

namespace pronk::optimize {

double sphere(const Eigen::VectorXd& x) { return x.squaredNorm(); }

double ellipsoid(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  double f = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double exponent = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    f += std::pow(1e6, exponent) * x[i] * x[i];
  }
  return f;
}

double rosenbrock(const Eigen::VectorXd& x) {
  double f = 0.0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    const double b = 1.0 - x[i];
    f += 100.0 * a * a + b * b;
  }
  return f;
}

double rastrigin(const Eigen::VectorXd& x) {
  double f = 10.0 * static_cast<double>(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) f += x[i] * x[i] - 10.0 * std::cos(2.0 * std::numbers::pi * x[i]);
  return f;
}

double evaluate(TestFunction f, const Eigen::VectorXd& x) {
  switch (f) {
    case TestFunction::sphere: return sphere(x);
    case TestFunction::ellipsoid: return ellipsoid(x);
    case TestFunction::rosenbrock: return rosenbrock(x);
    case TestFunction::rastrigin: return rastrigin(x);
  }
  return sphere(x);
}

const char* to_string(TestFunction f) {
  switch (f) {
    case TestFunction::sphere: return "sphere";
    case TestFunction::ellipsoid: return "ellipsoid";
    case TestFunction::rosenbrock: return "rosenbrock";
    case TestFunction::rastrigin: return "rastrigin";
  }
  return "sphere";
}

std::optional<TestFunction> parse_test_function(std::string_view name) {
  for (TestFunction f : {TestFunction::sphere, TestFunction::ellipsoid, TestFunction::rosenbrock, TestFunction::rastrigin})
    if (name == to_string(f)) return f;
  return std::nullopt;
}

}  // namespace pronk::optimize
