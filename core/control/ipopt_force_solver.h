#pragma once
// The reference force distribution: the same problem (force_distribution.h) solved by
// Ipopt (interior point, MUMPS). Pyramid mode has exactly the active-set solver's
// constraints and checks it; Cone mode uses the exact friction cone ||F_t|| <= mu F_n
// (with F_n >= F_min) in the smooth concave form mu F_n - sqrt(||F_t||^2 + delta^2) >= 0,
// delta = 1e-4 N: never outside the cone, at most ~1e-8 N inside it. Milliseconds per
// solve: for tests, benchmarks and offline checks, not for the control loop.
//
// Infeasible torque limits are widened exactly as the active-set solver does (with the
// pyramid), so both report InfeasibleLeastViolation on the same problems.
// Solves are serialised by a global mutex (sequential MUMPS is not re-entrant), so the
// class is safe to call from several threads, just not in parallel.
#include "control/force_distribution.h"

namespace pronk::control {

enum class FrictionModel { Pyramid, Cone };

struct IpoptSettings {
  FrictionModel friction = FrictionModel::Cone;
  double tolerance = 1e-12;   // Ipopt "tol"
  int max_iterations = 500;
};

class IpoptForceSolver final : public ForceDistributionSolver {
 public:
  explicit IpoptForceSolver(const IpoptSettings& settings = {}) : settings_(settings) {}
  ForceDistributionResult solve(const ForceDistributionProblem& problem) const override;
  const char* name() const override {
    return settings_.friction == FrictionModel::Cone ? "ipopt-cone" : "ipopt-pyramid";
  }

 private:
  IpoptSettings settings_;
};

}  // namespace pronk::control
