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
  // Integral action on the height, roll and pitch errors [N/(m s)], [Nm/(rad s)]: an
  // unknown load (a payload, a tool, a heavier battery) sinks and tilts the body under the
  // PD gains alone, and a sunk body bends its knees until they reach their torque limit.
  // It integrates the error averaged over a gait cycle beyond a band: a dynamic gait
  // tuned with its body some centimetres below the planned height (the flying trot's
  // 4.5 cm) keeps that height, and only a load beyond it is integrated away. Held while
  // fewer than two feet support the body, and bounded (control/load_integral.h).
  // 0 turns it off.
  double ki_vertical = 0.0, ki_roll = 0.0, ki_pitch = 0.0;
  double integral_band_m = 0.0;     // of the height error
  double integral_band_rad = 0.0;   // of the roll and pitch errors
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
    f(std::string_view("ki_vertical"), s.ki_vertical, param::Range{0.0, param::kInf, false, false, 0.0, 3000.0});
    f(std::string_view("ki_roll"), s.ki_roll, param::Range{0.0, param::kInf, false, false, 0.0, 1500.0});
    f(std::string_view("ki_pitch"), s.ki_pitch, param::Range{0.0, param::kInf, false, false, 0.0, 1500.0});
    f(std::string_view("integral_band_m"), s.integral_band_m, param::Range{0.0, 1.0, false, false, 0.0, 0.1});
    f(std::string_view("integral_band_rad"), s.integral_band_rad, param::Range{0.0, 1.0, false, false, 0.0, 0.2});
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

// The errors the integral action integrates, in the heading frame: height [m], roll and
// pitch [rad] (desired minus measured).
struct PostureError {
  double height = 0.0, roll = 0.0, pitch = 0.0;
};
PostureError posture_error(const BodyMotion& desired, const BodyMotion& measured);

// Desired wrench on the body. `com_offset` is the whole robot's CoM minus the base CoM
// (world frame), so that gravity compensation also covers the torque of the legs'
// weight about the base CoM, which is where the force distribution takes moments.
// `integral` is the time integral of posture_error (LoadIntegral), times the ki gains.
BodyWrench virtual_model(const VirtualModelGains& gains, const BodyMotion& desired, const BodyMotion& measured,
                         double total_mass_kg, const Eigen::Vector3d& gravity,
                         const Eigen::Vector3d& com_offset = Eigen::Vector3d::Zero(),
                         const PostureError& integral = {});

}  // namespace pronk::control
