#include "synthetic_robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pronk::estimate::test_support {

namespace {
constexpr double kPi = std::numbers::pi;
// Trot: LF and RH together, RF and LH half a cycle later.
constexpr std::array<double, 4> kLag = {0.0, 0.5, 0.5, 0.0};
}  // namespace

SyntheticRobot::SyntheticRobot(const model::RobotModel& model, const Motion& motion, double dt)
    : model_(model), m_(motion), dt_(dt) {}

Eigen::Isometry3d SyntheticRobot::pose(double t) const {
  const double w = 2 * kPi * m_.frequency_hz;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, m_.hip_height_m) + m_.velocity * t +
                    Eigen::Vector3d(0, m_.sway_m * std::sin(0.5 * w * t), m_.bob_m * std::sin(w * t));
  const double yaw = m_.yaw_rad * std::sin(0.5 * w * t);
  const double pitch = m_.pitch_rad * std::sin(w * t + 1.0);
  const double roll = m_.roll_rad * std::sin(w * t);
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

Eigen::Vector3d SyntheticRobot::velocity(double t) const {
  const double w = 2 * kPi * m_.frequency_hz;
  return m_.velocity + Eigen::Vector3d(0, 0.5 * w * m_.sway_m * std::cos(0.5 * w * t), w * m_.bob_m * std::cos(w * t));
}

Eigen::Vector3d SyntheticRobot::foothold(int leg, double t) const {
  Eigen::Vector3d p = pose(t) * model_.leg(leg).hip;
  p.z() = model_.leg(leg).foot_radius_m;   // flat ground at z = 0
  return p;
}

bool SyntheticRobot::in_stance(int leg, double t) const {
  if (!m_.trot) return true;
  const double u = t / m_.cycle_s - kLag[leg];
  return u - std::floor(u) < m_.duty;
}

Eigen::Vector3d SyntheticRobot::slid(int leg, double cycle, double t) const {
  if (leg != m_.slip_leg) return Eigen::Vector3d::Zero();
  const double t0 = m_.cycle_s * (cycle + kLag[leg]), t1 = t0 + m_.cycle_s * m_.duty;
  if (m_.slip_start_s < t0 || m_.slip_start_s >= t1) return Eigen::Vector3d::Zero();
  const double end = std::min(m_.slip_start_s + m_.slip_duration_s, t1);
  return m_.slip_velocity * std::clamp(t - m_.slip_start_s, 0.0, end - m_.slip_start_s);
}

Eigen::Vector3d SyntheticRobot::foot(int leg, double t) const {
  if (!m_.trot) return foothold(leg, 0.0);
  const double u = t / m_.cycle_s - kLag[leg];
  const double n = std::floor(u), phase = u - n;
  // Stance n is planted below the hip at mid-stance, so the legs stay well inside reach.
  auto hold = [&](double cycle) { return foothold(leg, m_.cycle_s * (cycle + kLag[leg] + 0.5 * m_.duty)); };
  if (phase < m_.duty) return hold(n) + slid(leg, n, t);
  const double s = (phase - m_.duty) / (1.0 - m_.duty);
  const double blend = 0.5 - 0.5 * std::cos(kPi * s);
  Eigen::Vector3d p = (1 - blend) * (hold(n) + slid(leg, n, t)) + blend * hold(n + 1);
  p.z() += 0.08 * std::sin(kPi * s);
  return p;
}

Sample SyntheticRobot::sample(int k) const {
  Sample s;
  s.time_s = k * dt_;
  s.pose = pose(s.time_s);
  s.velocity = velocity(s.time_s);
  if (k > 0) {
    const double t0 = (k - 1) * dt_;
    s.acceleration = (s.velocity - velocity(t0)) / dt_;
    // The body rate that turns the previous orientation into this one in one step, in
    // the world frame: what a perfect gyro integrated over the step would give.
    const Eigen::AngleAxisd step(pose(t0).linear().transpose() * s.pose.linear());
    s.angular_velocity = s.pose.linear() * (step.axis() * step.angle() / dt_);
  }
  for (int leg = 0; leg < 4; ++leg) {
    s.feet[leg] = foot(leg, s.time_s);
    s.contact[leg] = in_stance(leg, s.time_s);
    bool reachable = true;
    const Eigen::Vector3d in_base = s.pose.inverse() * s.feet[leg];
    s.q.segment<3>(3 * leg) = model_.inverse_kinematics(leg, in_base, &reachable);
    if (!reachable) throw std::logic_error("synthetic trajectory: a foot is out of reach");
  }
  return s;
}

}  // namespace pronk::estimate::test_support
