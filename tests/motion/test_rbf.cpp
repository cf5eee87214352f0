// RBF curves: the periodic hip height curve and the swing height curve.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "motion/rbf.h"

using namespace pronk::motion;

namespace {
// Central difference of f at x.
template <class C>
double numeric_slope(const C& c, double x, double h = 1e-6) {
  return (c.value(x + h) - c.value(x - h)) / (2.0 * h);
}
}  // namespace

TEST(PeriodicRbf, PassesThroughItsKnots) {
  for (const std::vector<double>& knots : std::vector<std::vector<double>>{
           {0.0, 0.02, -0.01, 0.03}, {0.01, -0.02, 0.0, 0.04, -0.03}, {0.05}, {0.0, 0.1}, std::vector<double>(16, 0.0)}) {
    const PeriodicRbfCurve c(knots);
    const int n = static_cast<int>(knots.size());
    for (int k = 0; k < n; ++k) EXPECT_NEAR(c.value(static_cast<double>(k) / n), knots[k], 1e-12) << n << " knots";
  }
}

TEST(PeriodicRbf, ValueAndSlopeMatchAcrossThePeriod) {
  const PeriodicRbfCurve c({0.0, 0.03, -0.02, 0.01, 0.025});
  EXPECT_NEAR(c.value(0.0), c.value(1.0), 1e-12);
  EXPECT_NEAR(c.derivative(0.0), c.derivative(1.0), 1e-12);
  EXPECT_NEAR(c.value(1e-9), c.value(1.0 + 1e-9), 1e-12);
  // Not trivially so: the slope at the seam is not zero for these knots.
  EXPECT_GT(std::abs(c.derivative(0.0)), 1e-3);
  // And the left and right limits at the seam agree (no kink).
  EXPECT_NEAR(numeric_slope(c, 1.0), numeric_slope(c, 0.0), 1e-6);
}

TEST(PeriodicRbf, DerivativeIsTheSlopeOfTheValue) {
  const PeriodicRbfCurve c({0.02, -0.01, 0.04, 0.0});
  for (double x = 0.0; x <= 1.0; x += 0.05) EXPECT_NEAR(c.derivative(x), numeric_slope(c, x), 1e-7) << x;
}

TEST(PeriodicRbf, EqualKnotsGiveAFlatCurveAndNoKnotsZero) {
  const PeriodicRbfCurve c({0.03, 0.03, 0.03, 0.03});
  for (double x = 0.0; x < 1.0; x += 0.01) {
    EXPECT_NEAR(c.value(x), 0.03, 1e-12);
    EXPECT_NEAR(c.derivative(x), 0.0, 1e-12);
  }
  const PeriodicRbfCurve zero;
  EXPECT_EQ(zero.value(0.3), 0.0);
  EXPECT_EQ(zero.derivative(0.3), 0.0);
  EXPECT_THROW(PeriodicRbfCurve({0.0, std::nan("")}), std::invalid_argument);
}

TEST(SwingHeight, ZeroAtBothEndsWithZeroVelocity) {
  for (double apex_phase : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const SwingHeightCurve c(0.09, apex_phase);
    EXPECT_NEAR(c.value(1e-12), 0.0, 1e-12);
    EXPECT_NEAR(c.value(1.0 - 1e-12), 0.0, 1e-12);
    EXPECT_NEAR(c.derivative(0.0), 0.0, 1e-12);
    EXPECT_NEAR(c.derivative(1e-9), 0.0, 1e-6);
    EXPECT_NEAR(c.derivative(1.0 - 1e-9), 0.0, 1e-6);
  }
}

TEST(SwingHeight, ApexWhereAskedAndNeverBelowTheGround) {
  for (double apex_phase : {0.1, 0.3, 0.5, 0.65, 0.9}) {
    for (double apex : {0.05, 0.09, 0.15}) {
      const SwingHeightCurve c(apex, apex_phase);
      EXPECT_NEAR(c.value(apex_phase), apex, 1e-12);
      EXPECT_NEAR(c.derivative(apex_phase), 0.0, 1e-9);
      double best = -1.0, best_s = -1.0, prev = 0.0;
      for (int i = 1; i < 10000; ++i) {
        const double s = i / 10000.0, v = c.value(s);
        EXPECT_GE(v, 0.0);
        if (v > best) best = v, best_s = s;
        // Rises up to the apex, falls after it.
        if (s <= apex_phase) {
          EXPECT_GE(v, prev - 1e-15) << s;
        } else {
          EXPECT_LE(v, prev + 1e-15) << s;
        }
        prev = v;
      }
      EXPECT_LE(best, apex + 1e-12);
      EXPECT_NEAR(best_s, apex_phase, 1e-4);
    }
  }
}

TEST(SwingHeight, DerivativeIsTheSlopeOfTheValue) {
  const SwingHeightCurve c(0.09, 0.35);
  for (double s = 0.02; s < 1.0; s += 0.03) EXPECT_NEAR(c.derivative(s), numeric_slope(c, s), 1e-6) << s;
}

TEST(HermiteRbf, MeetsValuesAndSlopes) {
  const HermiteRbfCurve c({{0.0, 1.0, 0.5}, {0.4, -1.0, 0.0}, {1.0, 2.0, -3.0}}, 0.3);
  EXPECT_NEAR(c.value(0.0), 1.0, 1e-10);
  EXPECT_NEAR(c.derivative(0.0), 0.5, 1e-9);
  EXPECT_NEAR(c.value(0.4), -1.0, 1e-10);
  EXPECT_NEAR(c.derivative(0.4), 0.0, 1e-9);
  EXPECT_NEAR(c.value(1.0), 2.0, 1e-10);
  EXPECT_NEAR(c.derivative(1.0), -3.0, 1e-9);
  EXPECT_THROW(HermiteRbfCurve({{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}, 0.5), std::invalid_argument);
}
