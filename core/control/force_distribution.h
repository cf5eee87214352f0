#pragma once
// Force distribution, the paper's eq. (1)-(2): the ground reaction forces of the stance
// feet that best produce the virtual model's desired body force and torque,
//
//   minimise  (A x - b)^T S (A x - b) + x^T W x
//   s.t.      F_i^n >= F_min,  |F_i^t| <= mu F_i^n,  tau_min <= tau_i(F_i) <= tau_max
//
// with x = [F_1; ...; F_k], A = [I I ...; [r_1]x [r_2]x ...], b = [F_d; T_d].
//
// Conventions (all vectors in a world-aligned frame centred at the base CoM):
// - F_i is the ground reaction force: the force the ground exerts on foot i. A x is the
//   net force and torque (about the CoM) the feet exert on the robot.
// - Torque limits bound the joint torques the leg's actuators produce to hold F_i in a
//   static contact, tau_i = -J_i^T F_i + tau_offset_i (J_i = d foot / d q of that leg,
//   world-aligned; tau_offset e.g. the leg's gravity compensation). The paper writes
//   tau_min <= J^T F <= tau_max with F the force the foot exerts on the ground, -F_i.
// - Friction: the active-set solver (and IpoptForceSolver in Pyramid mode) uses the
//   inner 4-sided pyramid |t_k . F_i| <= (mu / sqrt 2) (n . F_i), k = 1, 2, with the
//   tangents of friction_tangents(n). It lies inside the exact cone, so its forces never
//   ask for more friction than mu. IpoptForceSolver in Cone mode uses the exact cone
//   ||F_t|| <= mu F_n.
//
// Degenerate cases return a defined answer, never NaN:
// - no stance foot: status NoStanceLegs, no forces, net wrench zero, objective b^T S b;
// - a foot whose friction, F_min and torque limits admit no force ("infeasible limits"):
//   that foot's torque limits are widened to include its least-violating force (the one
//   minimising the squared torque-limit excess inside the friction pyramid with
//   F_n >= F_min, the smallest such force), the QP is solved with the widened limits and
//   the status is InfeasibleLeastViolation. Friction and F_min always hold;
// - a non-finite or out-of-range input: status InvalidInput, zero forces, zero net
//   wrench, objective 0;
// - a numerical failure of the solver (or Ipopt not reaching its tolerance): status
//   SolverFailed, each foot gets its least-violating force (finite, inside the friction
//   pyramid, F_n >= F_min).
#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <utility>

#include "control/active_set_qp.h"

namespace pronk::control {

inline constexpr int kMaxStanceFeet = 4;

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using FootForces = std::array<Vec3, kMaxStanceFeet>;

// Joint torque limits of one stance leg: tau_min <= -J^T F + tau_offset <= tau_max.
// Limits may be infinite (-inf for tau_min, +inf for tau_max) to leave a side open;
// tau_min <= tau_max is required.
struct TorqueLimits {
  Mat3 jacobian = Mat3::Zero();              // d foot position / d (HAA, HFE, KFE), world-aligned [m/rad]
  Vec3 tau_min = Vec3::Constant(-20.0);      // [Nm]
  Vec3 tau_max = Vec3::Constant(20.0);       // [Nm]
  Vec3 tau_offset = Vec3::Zero();            // torque the leg adds regardless of F [Nm]
};

struct StanceFoot {
  Vec3 r = Vec3::Zero();          // foot position relative to the base CoM [m]
  Vec3 normal = Vec3::UnitZ();    // ground normal at the foot; any nonzero length
  double mu = 0.7;                // friction coefficient, >= 0
  double f_min = 2.0;             // minimum normal force F_min [N], >= 0
  std::optional<TorqueLimits> torque_limits;   // none: forces are not limited by torques
};

struct ForceDistributionProblem {
  std::array<StanceFoot, kMaxStanceFeet> feet{};
  int num_feet = 0;                          // feet[0 .. num_feet) are in stance
  Vec3 force_desired = Vec3::Zero();         // F_d [N]
  Vec3 torque_desired = Vec3::Zero();        // T_d about the CoM [Nm]
  // S = diag(s_diag) weights (F_x, F_y, F_z, T_x, T_y, T_z); entries >= 0.
  Vec6 s_diag = (Vec6() << 1.0, 1.0, 1.0, 20.0, 20.0, 5.0).finished();
  // W = diag(w_diag, w_diag, ...): the same (x, y, z) weights for every foot; entries > 0
  // (they make the QP strictly convex).
  Vec3 w_diag = Vec3::Constant(1e-5);

  // Appends a stance foot; returns its index in the result, or -1 if all slots are taken.
  int add_foot(const StanceFoot& foot);
};

enum class ForceDistributionStatus {
  Ok,
  InfeasibleLeastViolation,   // some torque limits could not be met; see above
  NoStanceLegs,
  InvalidInput,
  SolverFailed,
};
const char* to_string(ForceDistributionStatus status);

struct ForceDistributionResult {
  FootForces forces = zero_forces();   // forces[i] for problem.feet[i]; zero from num_feet on
  int num_feet = 0;
  Vec3 net_force = Vec3::Zero();       // sum F_i, the force achieved on the body
  Vec3 net_torque = Vec3::Zero();      // sum r_i x F_i
  double objective = 0.0;              // (A x - b)^T S (A x - b) + x^T W x
  ForceDistributionStatus status = ForceDistributionStatus::InvalidInput;
  int iterations = 0;                  // active-set changes (active set) or Ipopt iterations

  bool ok() const { return status == ForceDistributionStatus::Ok; }
  static FootForces zero_forces();
};

// The two tangents spanning the ground plane for a (nonzero) normal: t1 is the world x
// axis projected onto the plane (the y axis when the normal is within ~25 degrees of x),
// t2 = n x t1. For n = +z they are +x and +y. The pyramid's faces are normal to them.
std::pair<Vec3, Vec3> friction_tangents(const Vec3& normal);
// The coefficient of the inner pyramid: |t_k . F| <= pyramid_mu(mu) (n . F).
double pyramid_mu(double mu);

// (A x - b)^T S (A x - b) + x^T W x for the first problem.num_feet forces.
double force_distribution_objective(const ForceDistributionProblem& problem, const FootForces& forces);

class ForceDistributionSolver {
 public:
  virtual ~ForceDistributionSolver() = default;
  virtual ForceDistributionResult solve(const ForceDistributionProblem& problem) const = 0;
  virtual const char* name() const = 0;
};

// The default: Goldfarb-Idnani dual active set on Eigen (active_set_qp.h), friction
// pyramid. No heap allocation; a few microseconds for four feet.
class ActiveSetForceSolver final : public ForceDistributionSolver {
 public:
  explicit ActiveSetForceSolver(const QpSettings& settings = {}) : settings_(settings) {}
  ForceDistributionResult solve(const ForceDistributionProblem& problem) const override;
  const char* name() const override { return "active-set"; }

 private:
  QpSettings settings_;
};

enum class ForceSolverKind { ActiveSet, IpoptPyramid, IpoptCone };
std::unique_ptr<ForceDistributionSolver> make_force_solver(ForceSolverKind kind);

}  // namespace pronk::control
