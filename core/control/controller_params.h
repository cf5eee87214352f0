#pragma once
// Every tunable number of the motion controller (the preset's "control" section): the
// virtual model gains, the force distribution's weights and constraints, leg control and
// the contact state machine, and the control rate.
#include <string>
#include <string_view>

#include "control/contact_state.h"
#include "control/force_distribution.h"
#include "control/leg_control.h"
#include "control/virtual_model.h"
#include "param/scalar.h"

namespace pronk::control {

struct ForceDistributionParams : param::Visitable<ForceDistributionParams> {
  // S = diag(s_force_x, s_force_y, s_force_z, s_torque_x, s_torque_y, s_torque_z), the
  // priorities of the body wrench's components (starleth.md: the trot's); W = w I.
  double s_force_x = 1.0, s_force_y = 1.0, s_force_z = 1.0;
  double s_torque_x = 20.0, s_torque_y = 20.0, s_torque_z = 5.0;
  double w_regularization = 1e-5;
  // mu of the friction constraint (ETH's trot 0.7, static walk 0.8). Planning with less
  // (0.4 was tried) starves a trot of propulsion: the pyramid's inner approximation leaves
  // mu / sqrt(2) per axis, and a 0.25 m/s running trot slowed to 0.03 m/s. Slipping feet
  // are handled by slip_friction_coefficient instead.
  double friction_coefficient = 0.7;
  // For a foot the contact state machine found slipping: the support leg stays one but
  // may push almost only along the normal, so the foot grips again instead of being
  // dropped from the support (which left the body on fewer legs).
  double slip_friction_coefficient = 0.1;
  // Slippery ground: once any foot slips, every foot plans with at most this mu for
  // slippery_memory_s (0: off). A slip says the ground here is slippery, and the feet that
  // land next land on the same ground (a plank across the path): planning them with the
  // full cone asks it for the force that made the first foot slip.
  double slippery_friction_coefficient = 0.3;
  double slippery_memory_s = 0.0;
  double min_normal_force_n = 2.0;     // F_min
  double use_torque_limits = 1.0;      // 1: the (2014) joint torque constraints are on
  bool operator==(const ForceDistributionParams&) const = default;

  // What visit() walks (param::Visitable).
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    const param::Range weight{0.0, param::kInf, false, false, 0.1, 50.0};
    f(std::string_view("s_force_x"), s.s_force_x, weight);
    f(std::string_view("s_force_y"), s.s_force_y, weight);
    f(std::string_view("s_force_z"), s.s_force_z, weight);
    f(std::string_view("s_torque_x"), s.s_torque_x, weight);
    f(std::string_view("s_torque_y"), s.s_torque_y, weight);
    f(std::string_view("s_torque_z"), s.s_torque_z, weight);
    f(std::string_view("w_regularization"), s.w_regularization,
      param::Range{0.0, 1.0, true, false, 1e-7, 1e-3});
    f(std::string_view("friction_coefficient"), s.friction_coefficient, param::with_typical(param::closed(0.0, 2.0), 0.3, 1.0));
    f(std::string_view("slip_friction_coefficient"), s.slip_friction_coefficient,
      param::with_typical(param::closed(0.0, 2.0), 0.0, 0.4));
    f(std::string_view("slippery_friction_coefficient"), s.slippery_friction_coefficient,
      param::with_typical(param::closed(0.0, 2.0), 0.1, 0.6));
    f(std::string_view("slippery_memory_s"), s.slippery_memory_s, param::with_typical(param::closed(0.0, 10.0), 0.0, 2.0));
    f(std::string_view("min_normal_force_n"), s.min_normal_force_n, param::with_typical(param::closed(0.0, 100.0), 0.0, 20.0));
    f(std::string_view("use_torque_limits"), s.use_torque_limits, param::closed(0.0, 1.0));
  }
};

struct ControllerParams : param::Visitable<ControllerParams> {
  VirtualModelGains vmc;
  ForceDistributionParams force;
  LegControlParams legs;
  ContactParams contact;
  double control_rate_hz = 400.0;   // starleth.md: 2.5 ms
  // Time constant [s] of the complementary filter on the measured base position
  // (control/position_filter.h); 0, the default, is off.
  double base_position_filter_s = 0.0;
  bool operator==(const ControllerParams&) const = default;

  std::vector<param::FieldError> validate(std::string_view prefix = "control.") const;

  // Names: "vmc.kp_pitch", "force.s_torque_x", "legs.kp_hfe", "contact.slip_speed_mps",
  // "control_rate_hz" (the preset section prefixes them with "control.").
  // (visited through param::Visitable)
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    auto prefixed = [&f](const char* section) {
      return [&f, section](std::string_view name, auto& v, const param::Range& r) {
        const std::string full = std::string(section) + "." + std::string(name);
        f(std::string_view(full), v, r);
      };
    };
    s.vmc.visit(prefixed("vmc"));
    s.force.visit(prefixed("force"));
    s.legs.visit(prefixed("legs"));
    s.contact.visit(prefixed("contact"));
    f(std::string_view("control_rate_hz"), s.control_rate_hz, param::with_typical(param::closed(50.0, 2000.0), 100.0, 1000.0));
    f(std::string_view("base_position_filter_s"), s.base_position_filter_s,
      param::with_typical(param::closed(0.0, 0.2), 0.0, 0.05));
  }
};

}  // namespace pronk::control
