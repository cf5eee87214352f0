#pragma once
// Random force distribution problems around StarlETH's stance, and checks of a solution
// that do not rely on the solver's own bookkeeping: the constraints of eq. (2) evaluated
// from the problem data, and the objective of eq. (1) from an explicitly built A, S, W.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "control/force_distribution.h"
#include "model/robot_model.h"

namespace pronk::control::test {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double normal(double sigma) {
    // Box-Muller on our own uniforms, so the stream does not depend on libstdc++'s
    // normal_distribution.
    const double u1 = std::max(unit(), 1e-300), u2 = unit();
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  bool chance(double p) { return unit() < p; }
  int integer(int lo, int hi) { return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1)); }

 private:
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 engine_;
};

inline Eigen::Matrix3d rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// A stance posture of leg `leg`: hip abducted a little, thigh and knee bent the way
// StarlETH's knees bend ("X" configuration), foot 0.3 .. 0.48 m below the hip.
inline model::LegJoints random_stance_joints(const model::RobotModel& robot, int leg, Random& rng) {
  const double knee_sign = robot.leg(leg).knee_sign;
  const double knee = knee_sign * rng.uniform(0.5, 1.6);
  const double hip_flexion = -knee / 2.0 + rng.uniform(-0.3, 0.3);
  return {rng.uniform(-0.2, 0.2), hip_flexion, knee};
}

struct CaseOptions {
  bool torque_limits = true;   // give most feet torque limits
};

// 1 to 4 stance feet of StarlETH in a random base pose, tilted ground on some feet,
// desired wrenches from gentle to unreachable (pulling the robot down, huge torques),
// random S and W on some cases.
inline ForceDistributionProblem random_problem(const model::RobotModel& robot, Random& rng,
                                               const CaseOptions& options = {}) {
  ForceDistributionProblem p;
  const Eigen::Matrix3d base = rotation(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-M_PI, M_PI));
  const Eigen::Vector3d com(rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), rng.uniform(-0.03, 0.0));
  const int feet = rng.integer(1, 4);
  std::array<int, 4> legs = {0, 1, 2, 3};
  for (int i = 3; i > 0; --i) std::swap(legs[i], legs[rng.integer(0, i)]);
  for (int k = 0; k < feet; ++k) {
    const int leg = legs[k];
    const model::LegJoints q = random_stance_joints(robot, leg, rng);
    StanceFoot foot;
    foot.r = base * (robot.foot_position(leg, q) - com);
    if (rng.chance(0.3))
      foot.normal = rotation(rng.uniform(-0.35, 0.35), rng.uniform(-0.35, 0.35), 0.0) * Eigen::Vector3d::UnitZ();
    if (rng.chance(0.1)) foot.normal *= rng.uniform(0.5, 3.0);   // the normal need not be unit
    foot.mu = rng.uniform(0.3, 1.0);
    foot.f_min = rng.chance(0.8) ? 2.0 : rng.uniform(0.0, 15.0);
    if (options.torque_limits && rng.chance(0.8)) {
      TorqueLimits t;
      t.jacobian = base * robot.foot_jacobian(leg, q);
      for (int j = 0; j < 3; ++j) {
        t.tau_max(j) = rng.uniform(20.0, 30.0);
        t.tau_min(j) = -rng.uniform(20.0, 30.0);
        t.tau_offset(j) = rng.uniform(-2.0, 2.0);   // like a leg's gravity compensation
      }
      if (rng.chance(0.3)) {
        // KFE limited in the supporting direction only, as StarlETH's controller does.
        if (rng.chance(0.5)) t.tau_min(2) = -std::numeric_limits<double>::infinity();
        else t.tau_max(2) = std::numeric_limits<double>::infinity();
      }
      foot.torque_limits = t;
    }
    p.add_foot(foot);
  }
  const double weight = 26.8 * 9.81;
  const double scale = rng.chance(0.15) ? 8.0 : 1.0;
  p.force_desired = Eigen::Vector3d(rng.normal(40.0), rng.normal(40.0), rng.uniform(-0.3, 1.6) * weight) * scale;
  p.torque_desired = Eigen::Vector3d(rng.normal(15.0), rng.normal(15.0), rng.normal(8.0)) * scale;
  if (rng.chance(0.3))
    for (int j = 0; j < 6; ++j) p.s_diag(j) = rng.uniform(0.5, 30.0);
  if (rng.chance(0.3)) p.w_diag = Eigen::Vector3d(rng.uniform(1e-6, 1e-3), rng.uniform(1e-6, 1e-3), rng.uniform(1e-6, 1e-3));
  return p;
}

// Eq. (1) from A, S and W written out as matrices.
inline double objective(const ForceDistributionProblem& p, const FootForces& forces) {
  const int n = 3 * p.num_feet;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, n);
  Eigen::VectorXd x(n), w(n);
  for (int i = 0; i < p.num_feet; ++i) {
    const Eigen::Vector3d& r = p.feet[i].r;
    A.block<3, 3>(0, 3 * i).setIdentity();
    A.block<3, 3>(3, 3 * i) << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    x.segment<3>(3 * i) = forces[i];
    w.segment<3>(3 * i) = p.w_diag;
  }
  Eigen::VectorXd b(6);
  b << p.force_desired, p.torque_desired;
  const Eigen::VectorXd e = A * x - b;
  return e.dot(p.s_diag.asDiagonal() * e) + x.dot(w.asDiagonal() * x);
}

enum class Friction { Pyramid, Cone };

// Largest violation of eq. (2) [N or Nm]: F_min, the friction pyramid (inner, mu/sqrt 2,
// on friction_tangents) or the exact cone, and the torque limits on -J^T F + offset.
// -inf where a kind of constraint is absent.
struct Violation {
  static constexpr double kNone = -std::numeric_limits<double>::infinity();
  double normal = kNone, friction = kNone, torque = kNone;
  double max() const { return std::max({normal, friction, torque}); }
};
inline Violation violation(const ForceDistributionProblem& p, const FootForces& forces, Friction friction) {
  Violation v;
  for (int i = 0; i < p.num_feet; ++i) {
    const StanceFoot& foot = p.feet[i];
    const Eigen::Vector3d n = foot.normal.normalized();
    const Eigen::Vector3d& f = forces[i];
    const double fn = n.dot(f);
    v.normal = std::max(v.normal, foot.f_min - fn);
    if (friction == Friction::Pyramid) {
      const auto [t1, t2] = friction_tangents(foot.normal);
      EXPECT_NEAR(t1.dot(n), 0.0, 1e-12);
      EXPECT_NEAR(t2.dot(n), 0.0, 1e-12);
      EXPECT_NEAR(t1.dot(t2), 0.0, 1e-12);
      const double limit = foot.mu / std::sqrt(2.0) * fn;
      v.friction = std::max({v.friction, std::abs(t1.dot(f)) - limit, std::abs(t2.dot(f)) - limit});
    } else {
      v.friction = std::max(v.friction, (f - fn * n).norm() - foot.mu * fn);
    }
    if (foot.torque_limits) {
      const TorqueLimits& t = *foot.torque_limits;
      const Eigen::Vector3d tau = -t.jacobian.transpose() * f + t.tau_offset;
      for (int j = 0; j < 3; ++j) v.torque = std::max({v.torque, tau(j) - t.tau_max(j), t.tau_min(j) - tau(j)});
    }
  }
  return v;
}

inline bool all_finite(const ForceDistributionResult& r) {
  for (const auto& f : r.forces)
    if (!f.allFinite()) return false;
  return r.net_force.allFinite() && r.net_torque.allFinite() && std::isfinite(r.objective);
}

// The comparison of issue 4: on `count` random stance problems the active-set forces
// satisfy every constraint within 1e-8, their objective equals Ipopt's with the same
// pyramid within 1e-6 relative, and the exact-cone Ipopt forces never leave the cone.
void check_against_ipopt(int count, std::uint64_t seed);

}  // namespace pronk::control::test
