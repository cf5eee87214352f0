#include "motion/rbf.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pronk::motion {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double von_mises(double kappa, double d) { return std::exp(kappa * (std::cos(kTwoPi * d) - 1.0)); }
double von_mises_slope(double kappa, double d) { return -kTwoPi * kappa * std::sin(kTwoPi * d) * von_mises(kappa, d); }

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be finite");
}

}  // namespace

PeriodicRbfCurve::PeriodicRbfCurve(std::vector<double> knots) : knots_(std::move(knots)) {
  const int n = static_cast<int>(knots_.size());
  for (double k : knots_) require_finite(k, "knot value");
  if (n == 0) return;
  // Near d = 0 the kernel is a Gaussian of standard deviation 1 / (2 pi sqrt(kappa)) in
  // phase; make that one knot spacing 1 / N.
  kappa_ = n * n / (kTwoPi * kTwoPi);
  // [K 1; 1^T 0] [w; c] = [y; 0]: interpolation plus zero-sum weights.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + 1, n + 1);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a(i, j) = von_mises(kappa_, static_cast<double>(i - j) / n);
    a(i, n) = a(n, i) = 1.0;
    rhs(i) = knots_[i];
  }
  const Eigen::VectorXd sol = a.fullPivLu().solve(rhs);
  weights_.assign(sol.data(), sol.data() + n);
  constant_ = sol(n);
}

double PeriodicRbfCurve::value(double phase) const {
  const int n = static_cast<int>(knots_.size());
  double v = constant_;
  for (int j = 0; j < n; ++j) v += weights_[j] * von_mises(kappa_, phase - static_cast<double>(j) / n);
  return v;
}

double PeriodicRbfCurve::derivative(double phase) const {
  const int n = static_cast<int>(knots_.size());
  double d = 0.0;
  for (int j = 0; j < n; ++j) d += weights_[j] * von_mises_slope(kappa_, phase - static_cast<double>(j) / n);
  return d;
}

namespace {
// Gaussian g(r) = exp(-(r / w)^2) and its first two derivatives in r.
struct Gauss {
  double w;
  double g(double r) const { return std::exp(-(r * r) / (w * w)); }
  double g1(double r) const { return -2.0 * r / (w * w) * g(r); }
  double g2(double r) const { return (4.0 * r * r / (w * w * w * w) - 2.0 / (w * w)) * g(r); }
};
}  // namespace

HermiteRbfCurve::HermiteRbfCurve(std::vector<Point> points, double width)
    : points_(std::move(points)), width_(width) {
  const int n = static_cast<int>(points_.size());
  if (n < 1) throw std::invalid_argument("HermiteRbfCurve needs at least one point");
  if (!(width > 0.0) || !std::isfinite(width)) throw std::invalid_argument("HermiteRbfCurve width must be > 0");
  for (const auto& p : points_) {
    require_finite(p.x, "point position");
    require_finite(p.value, "point value");
    require_finite(p.slope, "point slope");
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (points_[i].x == points_[j].x) throw std::invalid_argument("HermiteRbfCurve points must be distinct");
  // f(x) = sum_j a_j g(x - x_j) + b_j g'(x - x_j); rows: values at x_i, then slopes.
  const Gauss k{width};
  Eigen::MatrixXd m(2 * n, 2 * n);
  Eigen::VectorXd rhs(2 * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double r = points_[i].x - points_[j].x;
      m(i, j) = k.g(r);
      m(i, n + j) = k.g1(r);
      m(n + i, j) = k.g1(r);
      m(n + i, n + j) = k.g2(r);
    }
    rhs(i) = points_[i].value;
    rhs(n + i) = points_[i].slope;
  }
  const Eigen::VectorXd sol = m.fullPivLu().solve(rhs);
  a_.assign(sol.data(), sol.data() + n);
  b_.assign(sol.data() + n, sol.data() + 2 * n);
}

double HermiteRbfCurve::value(double x) const {
  const Gauss k{width_};
  double v = 0.0;
  for (std::size_t j = 0; j < points_.size(); ++j) {
    const double r = x - points_[j].x;
    v += a_[j] * k.g(r) + b_[j] * k.g1(r);
  }
  return v;
}

double HermiteRbfCurve::derivative(double x) const {
  const Gauss k{width_};
  double d = 0.0;
  for (std::size_t j = 0; j < points_.size(); ++j) {
    const double r = x - points_[j].x;
    d += a_[j] * k.g1(r) + b_[j] * k.g2(r);
  }
  return d;
}

// Width 0.8 of the rise's unit interval: close to a smoothstep, monotone, no undershoot.
SwingHeightCurve::SwingHeightCurve(double apex_height, double apex_phase)
    : apex_height_(apex_height), apex_phase_(apex_phase), rise_({{0.0, 0.0, 0.0}, {1.0, 1.0, 0.0}}, 0.8) {
  require_finite(apex_height, "swing apex height");
  if (!(apex_phase > 0.0 && apex_phase < 1.0)) throw std::invalid_argument("swing apex phase must be in (0, 1)");
}

double SwingHeightCurve::value(double s) const {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  if (s <= apex_phase_) return apex_height_ * rise_.value(s / apex_phase_);
  return apex_height_ * rise_.value((1.0 - s) / (1.0 - apex_phase_));
}

double SwingHeightCurve::derivative(double s) const {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  if (s <= apex_phase_) return apex_height_ * rise_.derivative(s / apex_phase_) / apex_phase_;
  return -apex_height_ * rise_.derivative((1.0 - s) / (1.0 - apex_phase_)) / (1.0 - apex_phase_);
}

}  // namespace pronk::motion
