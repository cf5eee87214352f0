#pragma once
// Radial basis function curves of the motion generator (Section II-A): "radial basis
// function interpolation ... with additional constraints that they enforce periodic
// motions (both at the position and velocity levels) for the hips, or that they have zero
// velocity at the start and end, for the swing foot".
#include <vector>

namespace pronk::motion {

// A curve over the stride phase through N knots at phases k / N (k = 0..N-1) that repeats
// with period 1 in value and in every derivative. The paper's "5 evenly spaced knots" at
// 0, 0.25, ..., 1 (1 being 0 again) are N = 4 values here.
//
// Periodicity comes from the kernel rather than from extra constraints: the von Mises
// kernel exp(kappa (cos(2 pi d) - 1)) is smooth and periodic in the phase distance d, so
// any sum of them is. A constant term (with the weights summing to zero) makes equal knots
// give an exactly flat curve. kappa sets the kernel width to one knot spacing.
class PeriodicRbfCurve {
 public:
  // The zero curve (no knots).
  PeriodicRbfCurve() = default;
  // Knot values at phases k / N. Throws std::invalid_argument if a value is not finite.
  explicit PeriodicRbfCurve(std::vector<double> knots);

  double value(double phase) const;
  double derivative(double phase) const;   // d value / d phase
  const std::vector<double>& knots() const { return knots_; }

 private:
  std::vector<double> knots_;
  std::vector<double> weights_;
  double constant_ = 0.0;
  double kappa_ = 0.0;
};

// Generalised Hermite RBF interpolation on an interval: Gaussian kernels through points
// with prescribed values and slopes.
class HermiteRbfCurve {
 public:
  struct Point {
    double x, value, slope;
  };
  HermiteRbfCurve() = default;
  // `width` is the Gaussian's length scale. Throws std::invalid_argument for fewer than one
  // point, coinciding points or non-finite data.
  HermiteRbfCurve(std::vector<Point> points, double width);

  double value(double x) const;
  double derivative(double x) const;

 private:
  std::vector<Point> points_;
  std::vector<double> a_, b_;   // weights of the kernels and of their derivatives
  double width_ = 1.0;
};

// The swing foot's height over the swing phase s in [0, 1]: 0 at lift-off and touch-down
// with zero velocity there, and its apex `apex_height` at `apex_phase` with zero velocity
// (so the apex is exactly where asked). One Gaussian-Hermite RBF through three points
// overshoots below the ground when the apex is off centre, so the curve is two: a rise
// from (0, 0) to (1, 1) with zero slopes at both ends (monotone), scaled onto [0, apex]
// and, mirrored, onto [apex, 1]. They join with zero slope: continuous in position and
// velocity. Outside [0, 1] the height is 0.
class SwingHeightCurve {
 public:
  SwingHeightCurve() : SwingHeightCurve(0.09, 0.5) {}
  // apex_phase in (0, 1); MotionParams keeps it in [0.1, 0.9].
  SwingHeightCurve(double apex_height, double apex_phase);

  double value(double s) const;
  double derivative(double s) const;   // d height / d s
  double apex_height() const { return apex_height_; }
  double apex_phase() const { return apex_phase_; }

 private:
  double apex_height_ = 0.0, apex_phase_ = 0.5;
  HermiteRbfCurve rise_;
};

}  // namespace pronk::motion
