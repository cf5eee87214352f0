#include "render/camera.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace pronk::render {

static double radians(double deg) { return deg * std::numbers::pi / 180.0; }

Eigen::Vector3d Camera::eye() const {
  const double az = radians(view.azimuth_deg), el = radians(view.elevation_deg);
  return target + view.distance_m * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

Eigen::Matrix4f Camera::view_matrix() const {
  const Eigen::Vector3d e = eye();
  const Eigen::Vector3d f = (target - e).normalized();
  Eigen::Vector3d up(0, 0, 1);
  if (std::abs(f.dot(up)) > 0.999) up = Eigen::Vector3d(1, 0, 0);  // looking straight down
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m.cast<float>();
}

Eigen::Matrix4f Camera::projection_matrix(double aspect, double n, double f) const {
  const double t = 1.0 / std::tan(radians(view.fov_y_deg) / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m.cast<float>();
}

std::optional<CameraView> parse_camera_view(const std::string& text) {
  CameraView v;
  if (text == "three-quarter") return v;
  if (text == "side") {
    v.azimuth_deg = 90;
    v.elevation_deg = 8;
    return v;
  }
  if (text == "front") {
    v.azimuth_deg = 0;
    v.elevation_deg = 12;
    return v;
  }
  if (text == "top") {
    v.azimuth_deg = 90;
    v.elevation_deg = 80;
    v.distance_m = 3.0;
    return v;
  }
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  if (!(in >> v.distance_m >> c1 >> v.azimuth_deg >> c2 >> v.elevation_deg) || c1 != ',' || c2 != ',') return std::nullopt;
  in >> std::ws;
  if (!in.eof()) return std::nullopt;
  if (!(v.distance_m >= 0.3 && v.distance_m <= 50) || !std::isfinite(v.azimuth_deg) ||
      !(v.elevation_deg >= 0 && v.elevation_deg <= 89))
    return std::nullopt;
  return v;
}

Camera FollowCamera::update(const Eigen::Vector3d& base_position, double dt_s) {
  const Eigen::Vector2d base_xy = base_position.head<2>();
  if (!initialised_ || tau_s_ <= 0) {
    target_xy_ = base_xy;
    initialised_ = true;
  } else {
    target_xy_ += (1.0 - std::exp(-dt_s / tau_s_)) * (base_xy - target_xy_);
  }
  Camera camera;
  camera.view = view_;
  camera.target = Eigen::Vector3d(target_xy_.x(), target_xy_.y(), target_height_m_);
  return camera;
}

}  // namespace pronk::render
