#pragma once
// Everything that defines a closed-loop roll-out apart from the robot model: the gait,
// motion and control parameters, the commanded motion over time and the simulation
// settings. A preset file holds one Setup (plus optimization settings); a roll-out is a
// pure function of it.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller_params.h"
#include "gait/aps.h"
#include "gait/transition.h"
#include "motion/motion_params.h"
#include "motion/motion_plan.h"
#include "actuate/actuator.h"
#include "estimate/estimator_params.h"
#include "param/scalar.h"
#include "sim/engine_kind.h"
#include "rollout/command_ranges.h"
#include "rollout/gait_family.h"
#include "rollout/sensor.h"

namespace pronk::rollout {

// One knot of a speed schedule: the forward speed commanded at a gait time.
struct SpeedKnot {
  double t_s = 0.0;
  double forward_mps = 0.0;
  bool operator==(const SpeedKnot&) const = default;
};

// The desired motion over time: a forward speed ramped from start to end over a number
// of strides after the gait starts (the paper's flying trot: 0 to 0.25 m/s within 10
// strides), constant lateral speed and yaw rate. Or, when `schedule` has knots, the
// forward speed they give, linear between knots in gait time and held after the last
// (0 -> top speed -> 0 for an automatic gait, whose strides change with the gait).
struct CommandProfile : param::Visitable<CommandProfile> {
  double forward_start_mps = 0.0;
  double forward_end_mps = 0.0;
  double ramp_strides = 10.0;
  double lateral_mps = 0.0;
  double yaw_rate_radps = 0.0;
  // Not tunable numbers, so not in visit(): preset/sections.cpp reads and writes them.
  std::vector<SpeedKnot> schedule;
  bool operator==(const CommandProfile&) const = default;

  // The command `gait_time_s` after the gait started, with fore cycles of `cycle_s`.
  motion::Command at(double gait_time_s, double cycle_s) const;
  // When the forward speed stops changing (the ramp's end, or the schedule's last knot).
  double ramp_end_s(double cycle_s) const;
  // The forward distance the command asks for over the first `seconds` of gait.
  double distance_m(double seconds, double cycle_s) const;
  // The schedule's errors ("command.schedule[1].t_s is ..."): times from 0 on, rising.
  void check_schedule(const std::string& prefix, std::vector<param::FieldError>& errors) const;

  // What visit() walks (param::Visitable).
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    const param::Range speed =
        param::with_typical(param::closed(-kMaxForwardSpeedMps, kMaxForwardSpeedMps), -1.0, 1.0);
    f(std::string_view("forward_start_mps"), s.forward_start_mps, speed);
    f(std::string_view("forward_end_mps"), s.forward_end_mps, speed);
    f(std::string_view("ramp_strides"), s.ramp_strides, param::with_typical(param::closed(0.0, 1000.0), 0.0, 20.0));
    f(std::string_view("lateral_mps"), s.lateral_mps, speed);
    f(std::string_view("yaw_rate_radps"), s.yaw_rate_radps, param::with_typical(param::closed(-3.0, 3.0), -1.0, 1.0));
  }
};

struct SimulationSettings : param::Visitable<SimulationSettings> {
  double time_step_s = 0.001;      // physics step
  double settle_s = 0.5;           // standing still before the gait starts
  double ground_friction = 0.8;
  SensorNoise sensor;
  // The IMU, the encoders and the state estimator's noise model (listed under "sensor."
  // in files, beside SensorNoise's extra white noise).
  estimate::EstimatorParams estimator;
  // 1: the controller reads the state estimator's output; 0: the true base state (ideal
  // sensing, for comparison).
  double state_estimator = 1.0;
  actuate::ActuatorParams actuator;
  double seed = 1;                 // sensor noise seed (a whole number)
  // The physics engine ("engine" in files, "bullet" or "mujoco"): not a tunable number,
  // so not in visit(); preset/sections.cpp reads and writes it.
  sim::EngineKind engine = sim::EngineKind::Bullet;
  bool operator==(const SimulationSettings&) const = default;

  // What visit() walks (param::Visitable).
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    f(std::string_view("time_step_s"), s.time_step_s, param::with_typical(param::closed(1e-4, 0.005), 2.5e-4, 0.002));
    f(std::string_view("settle_s"), s.settle_s, param::with_typical(param::closed(0.0, 10.0), 0.0, 2.0));
    f(std::string_view("ground_friction"), s.ground_friction, param::with_typical(param::closed(0.0, 5.0), 0.2, 1.5));
    f(std::string_view("seed"), s.seed, param::with_typical(param::closed(0.0, 9007199254740992.0), 0.0, 1000.0));
    s.sensor.visit([&f](std::string_view name, auto& v, const param::Range& r) {
      const std::string full = "sensor." + std::string(name);
      f(std::string_view(full), v, r);
    });
    s.estimator.visit([&f](std::string_view name, auto& v, const param::Range& r) {
      const std::string full = "sensor." + std::string(name);
      f(std::string_view(full), v, r);
    });
    f(std::string_view("sensor.state_estimator"), s.state_estimator, param::closed(0.0, 1.0));
    s.actuator.visit([&f](std::string_view name, auto& v, const param::Range& r) {
      const std::string full = "actuator." + std::string(name);
      f(std::string_view(full), v, r);
    });
  }
};

// Visits every scalar of the five sections under its full name ("gait.duty_fore",
// "control.vmc.kp_pitch", ...): the one list that Setup, Preset, the GUI sliders and the
// optimizer's ParamSpace share.
template <class G, class M, class C, class Cmd, class Sim, class F>
void visit_setup_fields(G& gait, M& motion, C& control, Cmd& command, Sim& simulation, F& f) {
  auto under = [&f](const char* prefix) {
    return [&f, prefix](std::string_view name, auto& v, const param::Range& r) {
      const std::string full = std::string(prefix) + std::string(name);
      f(std::string_view(full), v, r);
    };
  };
  gait.visit(under("gait."));
  motion.visit(under("motion."));
  control.visit(under("control."));
  command.visit(under("command."));
  simulation.visit(under("simulation."));
}

// A gait transition during a roll-out (gait/transition.h): at gait time `at_s` the gait,
// motion and control parameters start blending to these over `strides` fore cycles, and
// the commanded speeds ramp from the command of that moment to this command's end values
// over the same strides. What `pronk eval --then` and the GUI's preset switch make.
struct GaitChange {
  double at_s = 0.0;
  double strides = 1.0;
  gait::Rephase rephase = gait::Rephase::LeastMovement;   // which legs move to the new phases
  std::string name;   // what reports call the new gait (its preset's name)
  gait::ApsParams gait;
  motion::MotionParams motion;
  control::ControllerParams control;
  CommandProfile command;
  bool operator==(const GaitChange&) const = default;
};

struct Setup {
  gait::ApsParams gait;
  motion::MotionParams motion;
  control::ControllerParams control;
  CommandProfile command;
  SimulationSettings simulation;
  // Gait transitions, in time order (not tunable numbers: visit() leaves them out).
  std::vector<GaitChange> changes;
  // The automatic gait: when it has members, the commanded speed picks the gait,
  // motion and control parameters from them (rollout/gait_family.h). Not with `changes`.
  GaitFamily family;
  bool operator==(const Setup&) const = default;

  template <class F>
  void visit(F&& f) {
    visit_setup_fields(gait, motion, control, command, simulation, f);
  }
  template <class F>
  void visit(F&& f) const {
    visit_setup_fields(gait, motion, control, command, simulation, f);
  }

  // Every bad field of every section, with its path ("gait.duty_fore", ...).
  std::vector<param::FieldError> validate() const;
};

}  // namespace pronk::rollout
