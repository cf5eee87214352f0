#pragma once
// The viewport's camera as the mouse moves it: orbit (azimuth, elevation), pan (moves the
// target in the ground plane), zoom (distance), and follow mode, in which the target
// trails the robot's base (render::FollowCamera's lag) plus the pan offset. Also the ray
// under a pixel, for grabbing the robot to push it.
#include <Eigen/Core>
#include <optional>

#include "render/camera.h"

namespace pronk::gui {

struct Ray {
  Eigen::Vector3d origin, direction;  // direction unit length
};

class CameraControl {
 public:
  CameraControl();

  // Mouse motion in pixels of a viewport `height` pixels tall.
  void orbit(double dx_px, double dy_px);
  void pan(double dx_px, double dy_px, double height_px);
  void zoom(double wheel_steps);
  void set_follow(bool follow);
  bool follow() const { return follow_; }

  // The camera for this frame; `base` is the robot's base position now.
  const render::Camera& update(const Eigen::Vector3d& base, double dt_s);
  const render::Camera& camera() const { return camera_; }
  // Back to the default view on the robot.
  void reset_view(const Eigen::Vector3d& base);

  // The ray through pixel (x, y) (origin top left) of a width x height viewport.
  Ray ray(double x_px, double y_px, double width_px, double height_px) const;

 private:
  render::FollowCamera follow_camera_;
  render::Camera camera_;
  render::CameraView view_;
  Eigen::Vector3d free_target_ = Eigen::Vector3d(0, 0, 0.3);
  Eigen::Vector2d pan_offset_ = Eigen::Vector2d::Zero();
  bool follow_ = true;
};

// Where a ray meets a sphere (nearest hit in front of its origin), or nullopt.
std::optional<double> ray_sphere(const Ray& ray, const Eigen::Vector3d& centre, double radius);
// Where a ray meets the horizontal plane z = height, or nullopt if parallel or behind.
std::optional<Eigen::Vector3d> ray_plane_z(const Ray& ray, double height);

// Pushing the robot with the mouse: a horizontal spring from the base to the point under
// the mouse in the base's height plane, stiffness [N/m], at most max_force [N].
Eigen::Vector3d push_force(const Eigen::Vector3d& base, const Eigen::Vector3d& grab_point, double stiffness_npm = 800.0,
                           double max_force_n = 400.0);

}  // namespace pronk::gui
