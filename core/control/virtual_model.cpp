#include "control/virtual_model.h"

#include <cmath>

namespace pronk::control {

Eigen::Matrix3d heading_frame(const Eigen::Quaterniond& orientation) {
  const Eigen::Vector3d x = orientation * Eigen::Vector3d::UnitX();
  const double yaw = std::atan2(x.y(), x.x());
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

namespace {
Eigen::Vector3d rotation_error(const BodyMotion& desired, const BodyMotion& measured) {
  // The rotation vector taking the measured attitude to the desired (Eigen gives the
  // shortest rotation, angle in [0, pi]).
  const Eigen::AngleAxisd err(desired.orientation * measured.orientation.conjugate());
  return err.angle() * err.axis();
}
}  // namespace

PostureError posture_error(const BodyMotion& desired, const BodyMotion& measured) {
  const Eigen::Matrix3d H = heading_frame(measured.orientation);
  const Eigen::Vector3d e_rot_h = H.transpose() * rotation_error(desired, measured);
  return {desired.position.z() - measured.position.z(), e_rot_h.x(), e_rot_h.y()};
}

BodyWrench virtual_model(const VirtualModelGains& g, const BodyMotion& desired, const BodyMotion& measured,
                         double total_mass_kg, const Eigen::Vector3d& gravity, const Eigen::Vector3d& com_offset,
                         const PostureError& integral) {
  const Eigen::Matrix3d H = heading_frame(measured.orientation);
  const Eigen::Vector3d kp_lin(g.heading.kp, g.lateral.kp, g.vertical.kp);
  const Eigen::Vector3d kd_lin(g.heading.kd, g.lateral.kd, g.vertical.kd);
  const Eigen::Vector3d kff_lin(g.heading.kff, g.lateral.kff, g.vertical.kff);
  const Eigen::Vector3d kp_ang(g.roll.kp, g.pitch.kp, g.yaw.kp);
  const Eigen::Vector3d kd_ang(g.roll.kd, g.pitch.kd, g.yaw.kd);
  const Eigen::Vector3d kff_ang(g.roll.kff, g.pitch.kff, g.yaw.kff);

  const Eigen::Vector3d e_pos = H.transpose() * (desired.position - measured.position);
  const Eigen::Vector3d e_vel = H.transpose() * (desired.linear_velocity - measured.linear_velocity);
  const Eigen::Vector3d v_des = H.transpose() * desired.linear_velocity;
  Eigen::Vector3d f_heading = kp_lin.cwiseProduct(e_pos) + kd_lin.cwiseProduct(e_vel) + kff_lin.cwiseProduct(v_des);
  f_heading.z() += g.ki_vertical * integral.height;

  const Eigen::Vector3d e_rot_h = H.transpose() * rotation_error(desired, measured);
  const Eigen::Vector3d e_omega_h = H.transpose() * (desired.angular_velocity - measured.angular_velocity);
  const Eigen::Vector3d w_des_h = H.transpose() * desired.angular_velocity;
  Eigen::Vector3d t_heading =
      kp_ang.cwiseProduct(e_rot_h) + kd_ang.cwiseProduct(e_omega_h) + kff_ang.cwiseProduct(w_des_h);
  t_heading.x() += g.ki_roll * integral.roll;
  t_heading.y() += g.ki_pitch * integral.pitch;

  BodyWrench w;
  const Eigen::Vector3d weight = total_mass_kg * gravity;
  w.force = H * f_heading - weight;
  // The ground must also cancel the torque of the robot's weight about the base CoM.
  w.torque = H * t_heading - com_offset.cross(weight);
  return w;
}

}  // namespace pronk::control
