// Leg kinematics of the HAA-HFE-KFE leg: forward kinematics and Jacobians from the
// URDF's joint frames, and the closed-form inverse kinematics of that topology.
#include <algorithm>
#include <cmath>

#include "model/robot_model.h"

namespace pronk::model {
double RobotModel::total_mass() const {
  double m = base_.mass_kg;
  for (const auto& leg : legs_)
    for (const auto& link : leg.links) m += link.mass_kg;
  return m;
}

Vec3 RobotModel::com(const JointVector& q) const {
  std::array<LegFrames, kNumLegs> frames;
  for (int leg = 0; leg < kNumLegs; ++leg) frames[leg] = leg_frames(leg, q.segment<3>(3 * leg));
  return com(frames);
}

Vec3 RobotModel::com(const std::array<LegFrames, kNumLegs>& frames) const {
  Vec3 weighted = base_.mass_kg * base_.com;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int k = 0; k < kJointsPerLeg; ++k)
      weighted += legs_[leg].links[k].mass_kg * (frames[leg][k] * legs_[leg].links[k].com);
  return weighted / total_mass();
}

LegFrames RobotModel::leg_frames(int leg, const LegJoints& q) const {
  // Composed as rotation and translation, not as 4x4 transforms (callers that need
  // several quantities of a leg pass these frames on instead of recomputing them).
  const LegInfo& L = legs_[leg];
  LegFrames f;
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const JointInfo& j = L.joints[k];
    p += R * j.origin;
    R = R * Eigen::AngleAxisd(q[k], j.axis).toRotationMatrix();
    f[k].linear() = R;
    f[k].translation() = p;
    f[k].makeAffine();
  }
  f[3] = f[2];
  f[3].translation() = R * L.foot_in_shank + p;
  return f;
}

Vec3 RobotModel::foot_position(int leg, const LegJoints& q) const {
  return leg_frames(leg, q)[3].translation();
}

Mat3 RobotModel::foot_jacobian(int leg, const LegJoints& q) const { return foot_jacobian(leg, leg_frames(leg, q)); }

Mat3 RobotModel::foot_jacobian(int leg, const LegFrames& f) const {
  const Vec3 foot = f[3].translation();
  Mat3 J;
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const Vec3 axis = f[k].linear() * legs_[leg].joints[k].axis;
    J.col(k) = axis.cross(foot - f[k].translation());
  }
  return J;
}

LegJoints RobotModel::inverse_kinematics(int leg, const Vec3& foot_in_base, bool* reachable) const {
  const LegInfo& L = legs_[leg];
  const double l0 = L.segment_lengths_m[0], l1 = L.segment_lengths_m[1], l2 = L.segment_lengths_m[2];
  const Vec3 p = foot_in_base - L.hip;
  bool ok = true;

  // HAA: the rest of the leg lies in the plane y = d of the hip link (d the HFE's lateral
  // offset, 0 for StarlETH). In that link's frame the foot is at (., d, -h), h its depth
  // below the HAA axis; rotating by q0 about x must give (p_y, p_z):
  // p_y = d cos(q0) + h sin(q0), p_z = d sin(q0) - h cos(q0). With r^2 = p_y^2 + p_z^2 =
  // d^2 + h^2, q0 = atan2(p_y, -p_z) - atan2(d, h).
  const double d = L.lateral_offset_m;
  double r_yz = std::hypot(p.y(), p.z());
  if (r_yz < std::abs(d) + 1e-9) {  // foot on (or inside) the cylinder the offset sweeps
    r_yz = std::abs(d) + 1e-9;
    ok = false;
  }
  // d == 0 (StarlETH) leaves h = r_yz and atan2(0, h) == 0: its angles are as before.
  const double h = d == 0.0 ? r_yz : std::sqrt(r_yz * r_yz - d * d);
  const double q0 = std::atan2(p.y(), -p.z()) - std::atan2(d, h);

  // Sagittal two-link problem from HFE, angles measured from the leg's -z axis:
  // X = l1 sin(q1) + l2 sin(q1+q2) points backwards (-x), Z = l1 cos(q1) + l2 cos(q1+q2) down.
  double X = -p.x();
  double Z = h - l0;
  double r = std::hypot(X, Z);
  const double r_max = l1 + l2, r_min = std::abs(l1 - l2);
  if (r > r_max || r < r_min) {
    ok = false;
    const double target = std::clamp(r, r_min + 1e-12, r_max - 1e-12);
    if (r < 1e-12) {
      X = 0;
      Z = target;
    } else {
      X *= target / r;
      Z *= target / r;
    }
    r = target;
  }
  const double c2 = std::clamp((r * r - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0);
  const double q2 = L.knee_sign * std::acos(c2);
  const double q1 = std::atan2(X, Z) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  if (reachable) *reachable = ok;
  return LegJoints(q0, q1, q2);
}

bool RobotModel::within_limits(int leg, const LegJoints& q) const {
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const auto& j = legs_[leg].joints[k];
    if (q[k] < j.lower_rad || q[k] > j.upper_rad) return false;
  }
  return true;
}

LegJoints RobotModel::gravity_torques(int leg, const LegJoints& q, const Vec3& gravity_in_base) const {
  return gravity_torques(leg, leg_frames(leg, q), gravity_in_base);
}

LegJoints RobotModel::gravity_torques(int leg, const LegFrames& f, const Vec3& gravity_in_base) const {
  LegJoints tau = LegJoints::Zero();
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const Vec3 axis = f[k].linear() * legs_[leg].joints[k].axis;
    for (int j = k; j < kJointsPerLeg; ++j) {
      const LinkInertia& link = legs_[leg].links[j];
      const Vec3 com = f[j] * link.com;
      // Generalised gravity force of link j on joint k is (axis x (c - p))^T m g;
      // holding the leg needs its negative.
      tau[k] -= axis.cross(com - f[k].translation()).dot(link.mass_kg * gravity_in_base);
    }
  }
  return tau;
}

double RobotModel::max_reach(int leg) const {
  return legs_[leg].segment_lengths_m[1] + legs_[leg].segment_lengths_m[2];
}

double RobotModel::min_reach(int leg) const {
  return std::abs(legs_[leg].segment_lengths_m[1] - legs_[leg].segment_lengths_m[2]);
}

RobotModel RobotModel::with_limits(double range_margin_rad, double effort_limit_nm) const {
  RobotModel m = *this;
  for (auto& leg : m.legs_)
    for (auto& j : leg.joints) {
      // Never narrower than a tenth of the range: the joint must still move.
      const double margin = std::clamp(range_margin_rad, 0.0, 0.45 * (j.upper_rad - j.lower_rad));
      j.lower_rad += margin;
      j.upper_rad -= margin;
      j.effort_nm = std::min(j.effort_nm, std::max(effort_limit_nm, 0.1));
    }
  return m;
}

RobotModel RobotModel::with_joint_limits(const JointVector& lower, const JointVector& upper,
                                         const JointVector& effort, const JointVector& velocity) const {
  RobotModel m = *this;
  for (int i = 0; i < kNumJoints; ++i) {
    JointInfo& j = m.legs_[i / kJointsPerLeg].joints[i % kJointsPerLeg];
    j.lower_rad = lower[i];
    j.upper_rad = upper[i];
    j.effort_nm = effort[i];
    j.velocity_radps = velocity[i];
  }
  return m;
}

RobotModel RobotModel::with_payload(double mass_kg, const Vec3& offset_in_base) const {
  RobotModel m = *this;
  if (!(mass_kg > 0)) return m;
  LinkInertia& b = m.base_;
  const double M = b.mass_kg, total = M + mass_kg;
  const Vec3 com = (M * b.com + mass_kg * offset_in_base) / total;
  // Parallel axis theorem for the trunk and the point mass about the new CoM.
  auto shift = [](double mass, const Vec3& d) {
    return Mat3(mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  // The simulation takes link inertias diagonal in the link frame; the products of inertia
  // a small off-centre payload adds (m x y: 0.018 kg m^2 for 3 kg at 0.1 m, 0.06 m against
  // the trunk's 0.226 about x) are dropped, the moments about the axes are kept.
  b.inertia = Mat3((b.inertia + shift(M, b.com - com) + shift(mass_kg, offset_in_base - com)).diagonal().asDiagonal());
  b.com = com;
  b.mass_kg = total;
  return m;
}

namespace {
template <class F>
JointVector per_joint(const RobotModel& m, F f) {
  JointVector v;
  for (int i = 0; i < kNumJoints; ++i) v[i] = f(m.joint(i));
  return v;
}
}  // namespace

JointVector RobotModel::lower_limits() const {
  return per_joint(*this, [](const JointInfo& j) { return j.lower_rad; });
}
JointVector RobotModel::upper_limits() const {
  return per_joint(*this, [](const JointInfo& j) { return j.upper_rad; });
}
JointVector RobotModel::effort_limits() const {
  return per_joint(*this, [](const JointInfo& j) { return j.effort_nm; });
}
JointVector RobotModel::velocity_limits() const {
  return per_joint(*this, [](const JointInfo& j) { return j.velocity_radps; });
}

}  // namespace pronk::model
