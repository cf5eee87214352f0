#pragma once
// Virtual model control (Gehring et al. 2013, the paper's Section II-B): a desired body
// force and torque from PD gains per axis of the heading frame (heading, lateral,
// vertical; roll, pitch, yaw), feed-forward terms on the desired velocity, and gravity
// compensation of the whole robot. The force distribution then asks the stance feet
// for this wrench.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string_view>

#include "param/scalar.h"

namespace pronk::control {

struct AxisGains {
  double kp = 0.0;   // [N/m] or [Nm/rad]
  double kd = 0.0;   // [N s/m] or [Nm s/rad]
  double kff = 0.0;  // feed-forward on the desired velocity [N s/m] or [Nm s/rad]
  bool operator==(const AxisGains&) const = default;
};

// Defaults: starleth.md's walking-trot gains.
struct VirtualModelGains : param::Visitable<VirtualModelGains> {
  AxisGains heading{0.0, 150.0, 60.0};
  AxisGains lateral{640.0, 100.0, 0.0};
  AxisGains vertical{600.0, 120.0, 0.0};
  AxisGains roll{400.0, 6.0, 0.0};
  AxisGains pitch{200.0, 9.0, 0.0};
  AxisGains yaw{0.0, 100.0, 0.0};
  bool operator==(const VirtualModelGains&) const = default;

  // Every gain as "kp_heading", "kd_pitch", "kff_yaw", ... (see param/scalar.h).
  // (visited through param::Visitable)
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    struct Axis {
      const char* name;
      decltype(&s.heading) gains;
      double kp_max, kd_max;
    };
    // Typical intervals are wide around the published gains; they bound the sliders and
    // the default optimisation box.
    const Axis axes[] = {{"heading", &s.heading, 2000, 600}, {"lateral", &s.lateral, 2000, 600},
                         {"vertical", &s.vertical, 3000, 600}, {"roll", &s.roll, 1500, 60},
                         {"pitch", &s.pitch, 1500, 60},        {"yaw", &s.yaw, 1000, 300}};
    static const char* kp_names[] = {"kp_heading", "kp_lateral", "kp_vertical", "kp_roll", "kp_pitch", "kp_yaw"};
    static const char* kd_names[] = {"kd_heading", "kd_lateral", "kd_vertical", "kd_roll", "kd_pitch", "kd_yaw"};
    static const char* kff_names[] = {"kff_heading", "kff_lateral", "kff_vertical", "kff_roll", "kff_pitch",
                                      "kff_yaw"};
    for (int i = 0; i < 6; ++i) {
      const param::Range nonneg{0.0, param::kInf, false, false, 0.0, axes[i].kp_max};
      f(std::string_view(kp_names[i]), axes[i].gains->kp, nonneg);
      f(std::string_view(kd_names[i]), axes[i].gains->kd,
        param::Range{0.0, param::kInf, false, false, 0.0, axes[i].kd_max});
      f(std::string_view(kff_names[i]), axes[i].gains->kff,
        param::Range{0.0, param::kInf, false, false, 0.0, 200.0});
    }
  }
};

// The body's desired and measured motion, world frame.
struct BodyMotion {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

struct BodyWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // world frame [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // world frame, about the base CoM [Nm]
};

// The heading frame: the base's yaw only. Gains act along its axes so that "heading"
// stays the walking direction whatever the body's roll and pitch.
Eigen::Matrix3d heading_frame(const Eigen::Quaterniond& orientation);

// Desired wrench on the body. `com_offset` is the whole robot's CoM minus the base CoM
// (world frame), so that gravity compensation also covers the torque of the legs'
// weight about the base CoM, which is where the force distribution takes moments.
BodyWrench virtual_model(const VirtualModelGains& gains, const BodyMotion& desired, const BodyMotion& measured,
                         double total_mass_kg, const Eigen::Vector3d& gravity,
                         const Eigen::Vector3d& com_offset = Eigen::Vector3d::Zero());

}  // namespace pronk::control
