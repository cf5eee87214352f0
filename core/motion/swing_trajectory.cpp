#include "motion/swing_trajectory.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace pronk::motion {

double blend(double s, double start, double end) {
  if (s <= start) return 0.0;
  if (s >= end) return 1.0;
  const double u = (s - start) / (end - start);
  return u * u * (3.0 - 2.0 * u);
}

double blend_derivative(double s, double start, double end) {
  if (s <= start || s >= end) return 0.0;
  const double u = (s - start) / (end - start);
  return 6.0 * u * (1.0 - u) / (end - start);
}

FootPoint swing_foot(const SwingInput& in, const MotionParams& p, const SwingHeightCurve& height) {
  const double s = std::clamp(in.phase, 0.0, 1.0);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(in.heading_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Work in the heading frame: x fore-aft, y lateral, z up.
  const Eigen::Vector3d delta = r.transpose() * (in.target - in.liftoff);
  const Eigen::Vector3d target_velocity = r.transpose() * in.target_velocity;
  const double bx = blend(s, 0.0, p.swing_fore_aft_end), dbx = blend_derivative(s, 0.0, p.swing_fore_aft_end);
  const double by = blend(s, p.swing_lateral_start, p.swing_lateral_end);
  const double dby = blend_derivative(s, p.swing_lateral_start, p.swing_lateral_end);
  const Eigen::Vector3d w(bx, by, bx), dw(dbx, dby, dbx);   // height base follows the fore-aft blend
  Eigen::Vector3d pos = w.cwiseProduct(delta);
  Eigen::Vector3d vel = in.phase_rate * dw.cwiseProduct(delta) + w.cwiseProduct(target_velocity);
  pos.z() += height.value(s);
  vel.z() += in.phase_rate * height.derivative(s);
  return {in.liftoff + r * pos, r * vel};
}

}  // namespace pronk::motion
