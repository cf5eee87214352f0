#pragma once
// The camera: an orbit around a target point, given by distance, azimuth and elevation,
// and a follow rule that moves the target with the robot.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace pronk::render {

struct CameraView {
  double distance_m = 2.2;
  // Azimuth of the camera around the target, counter-clockwise from the world +x axis
  // seen from above: 0 looks at the robot's front, 90 at its left side.
  double azimuth_deg = 65.0;
  double elevation_deg = 16.0;  // above the horizontal
  double fov_y_deg = 40.0;
};

struct Camera {
  CameraView view;
  Eigen::Vector3d target = Eigen::Vector3d(0, 0, 0.3);  // world point in the image centre [m]

  Eigen::Vector3d eye() const;
  Eigen::Matrix4f view_matrix() const;
  Eigen::Matrix4f projection_matrix(double aspect, double near_m = 0.05, double far_m = 400.0) const;
};

// Parses "--camera" values: a named view ("side", "front", "three-quarter", "top") or
// "DIST,AZ,EL" (metres, degrees, degrees). Returns nullopt for anything else; valid
// ranges are distance 0.3..50 m, azimuth any, elevation 0..89 degrees.
std::optional<CameraView> parse_camera_view(const std::string& text);

// Moves the camera target with the robot's base: the ground-plane position follows with
// a first-order lag (time constant tau) so that the body's bounce does not shake the
// picture; the height stays fixed. The first update snaps to the base.
class FollowCamera {
 public:
  explicit FollowCamera(CameraView view = {}, double target_height_m = 0.3, double tau_s = 0.25)
      : view_(view), target_height_m_(target_height_m), tau_s_(tau_s) {}
  Camera update(const Eigen::Vector3d& base_position, double dt_s);
  void reset() { initialised_ = false; }
  const CameraView& view() const { return view_; }
  void set_view(const CameraView& v) { view_ = v; }

 private:
  CameraView view_;
  double target_height_m_, tau_s_;
  bool initialised_ = false;
  Eigen::Vector2d target_xy_ = Eigen::Vector2d::Zero();
};

}  // namespace pronk::render
