#include "gui/camera_control.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace pronk::gui {

namespace {
constexpr double kTargetHeight_m = 0.3;
double radians(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace

CameraControl::CameraControl() : follow_camera_(render::CameraView{}, kTargetHeight_m) { view_ = render::CameraView{}; }

void CameraControl::orbit(double dx, double dy) {
  view_.azimuth_deg -= 0.3 * dx;
  view_.elevation_deg = std::clamp(view_.elevation_deg + 0.3 * dy, 1.0, 89.0);
}

void CameraControl::pan(double dx, double dy, double height_px) {
  // Metres per pixel at the target's distance, so the ground follows the mouse.
  const double m_per_px = 2.0 * view_.distance_m * std::tan(radians(view_.fov_y_deg) / 2) / std::max(height_px, 1.0);
  const double az = radians(view_.azimuth_deg);
  // Screen right and screen "into the picture" projected on the ground.
  const Eigen::Vector2d right(-std::sin(az), std::cos(az));
  const Eigen::Vector2d forward(-std::cos(az), -std::sin(az));
  const Eigen::Vector2d delta = (-dx * right + dy * forward) * m_per_px;
  if (follow_) pan_offset_ += delta;
  else free_target_.head<2>() += delta;
}

void CameraControl::zoom(double steps) { view_.distance_m = std::clamp(view_.distance_m * std::pow(0.88, steps), 0.4, 30.0); }

void CameraControl::set_follow(bool follow) {
  if (follow == follow_) return;
  follow_ = follow;
  if (follow) {
    pan_offset_.setZero();
    follow_camera_.reset();
  } else {
    free_target_ = camera_.target;  // stay where the picture is
  }
}

const render::Camera& CameraControl::update(const Eigen::Vector3d& base, double dt_s) {
  if (follow_) {
    follow_camera_.set_view(view_);
    camera_ = follow_camera_.update(base, dt_s);
    camera_.target.head<2>() += pan_offset_;
  } else {
    camera_.view = view_;
    camera_.target = free_target_;
  }
  return camera_;
}

void CameraControl::reset_view(const Eigen::Vector3d& base) {
  view_ = render::CameraView{};
  pan_offset_.setZero();
  free_target_ = Eigen::Vector3d(base.x(), base.y(), kTargetHeight_m);
  follow_camera_.reset();
}

Ray CameraControl::ray(double x, double y, double w, double h) const {
  const double aspect = w / std::max(h, 1.0);
  const Eigen::Matrix4d vp = (camera_.projection_matrix(aspect) * camera_.view_matrix()).cast<double>();
  const Eigen::Matrix4d inv = vp.inverse();
  const double nx = 2.0 * x / w - 1.0, ny = 1.0 - 2.0 * y / h;
  Eigen::Vector4d n = inv * Eigen::Vector4d(nx, ny, -1.0, 1.0);
  Eigen::Vector4d f = inv * Eigen::Vector4d(nx, ny, 1.0, 1.0);
  const Eigen::Vector3d p0 = n.head<3>() / n.w(), p1 = f.head<3>() / f.w();
  return {p0, (p1 - p0).normalized()};
}

std::optional<double> ray_sphere(const Ray& r, const Eigen::Vector3d& c, double radius) {
  const Eigen::Vector3d oc = r.origin - c;
  const double b = oc.dot(r.direction), disc = b * b - (oc.squaredNorm() - radius * radius);
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  if (-b - s > 0) return -b - s;
  if (-b + s > 0) return -b + s;
  return std::nullopt;
}

std::optional<Eigen::Vector3d> ray_plane_z(const Ray& r, double height) {
  if (std::abs(r.direction.z()) < 1e-9) return std::nullopt;
  const double t = (height - r.origin.z()) / r.direction.z();
  if (t <= 0) return std::nullopt;
  return r.origin + t * r.direction;
}

Eigen::Vector3d push_force(const Eigen::Vector3d& base, const Eigen::Vector3d& grab, double k, double max_f) {
  Eigen::Vector3d f = k * (grab - base);
  f.z() = 0.0;
  const double n = f.norm();
  if (n > max_f) f *= max_f / n;
  return f;
}

}  // namespace pronk::gui
