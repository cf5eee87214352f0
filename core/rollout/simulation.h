#pragma once
// Simulation: the closed loop of one robot, stepped one physics step at a time. A World,
// the sensor model and the Controller, with the controller's ticks at its own rate. The
// robot starts standing on its feet, is held by a joint PD for `settle_s`, then walks the
// setup's gait under the command profile. The GUI steps one of these live; roll-outs
// step one to the end.
#include <memory>
#include <optional>

#include "actuate/actuator.h"
#include "control/controller.h"
#include "model/robot_model.h"
#include "rollout/fall.h"
#include "rollout/onboard_sensing.h"
#include "rollout/sensor.h"
#include "rollout/setup.h"
#include "sim/world.h"

namespace pronk::rollout {

// The physics settings a setup asks for: its engine, step and ground friction.
sim::WorldSettings world_settings(const Setup& setup);

class Simulation {
 public:
  // Throws std::invalid_argument listing every bad field if the setup is invalid.
  Simulation(const model::RobotModel& model, const Setup& setup,
             control::ForceSolverKind solver = control::ForceSolverKind::ActiveSet);
  // The controller works with `model` while the physics simulates `physical` (a payload
  // the controller does not know of, a different ground): the stress scenarios. `physical`
  // must outlive the Simulation.
  Simulation(const model::RobotModel& model, const Setup& setup, const model::RobotModel& physical,
             const sim::WorldSettings& world_settings,
             control::ForceSolverKind solver = control::ForceSolverKind::ActiveSet);

  // Back to the standing start (terrain stays).
  void reset();
  // One physics step (and a control tick when one is due).
  void step();

  double time_s() const { return world_.time(); }
  // Time since the gait started; negative while settling.
  double gait_time_s() const { return world_.time() - setup_.simulation.settle_s; }
  bool walking() const { return gait_time_s() >= 0.0; }
  // The first fall since reset (it stays set; the simulation itself goes on).
  const FallCheck& fall() const { return fall_; }
  double fall_time_s() const { return fall_time_s_; }

  // Live changes (the GUI): parameters take effect at the next control tick without a
  // jump in the gait phase. Throws std::invalid_argument for an invalid setup.
  void set_setup(const Setup& setup);
  // The setup in effect: the one given, or after a gait change its target's gait, motion,
  // control and command. (The command that acts after a change ramps from the speed of
  // that moment to the target command's end speed over the blend: command().)
  const Setup& setup() const { return setup_; }
  // A gait transition now (GaitChange; its at_s is ignored): the setup's `changes` start
  // these by themselves at their times, the GUI when a preset or pattern is picked.
  // Throws std::invalid_argument for an invalid change.
  void begin_transition(const GaitChange& change);
  // The command profile in effect and the gait time it begins (0, or the LF touch-down at
  // which the last change's blend begins; before that the command holds). With a gait
  // family the profile waits while the gait class changes: its origin moves on by the
  // time each such change takes.
  const CommandProfile& command_profile() const { return profile_; }
  double command_origin_s() const { return command_origin_s_; }
  // Overrides the command profile (GUI sliders); nullopt returns to the profile.
  void set_command_override(std::optional<motion::Command> command) { command_override_ = command; }
  motion::Command command() const;

  const model::RobotModel& model() const { return model_; }
  sim::World& world() { return world_; }
  const sim::World& world() const { return world_; }
  const sim::RobotState& state() const { return world_.state(); }
  const control::Controller& controller() const { return controller_; }
  const control::Measurement& measurement() const { return measurement_; }
  int estimator_slips() const { return sensing_.estimator_slips(); }
  // The actuators between the controller and the physics (clamps, delay, lag, limits).
  const actuate::ActuatorModel& actuators() const { return actuators_; }
  // With a gait family: the name of the member the robot runs (the nearer one), else "".
  const std::string& family_member() const { return family_member_; }
  // Whether the last step() ran a control tick.
  bool ticked() const { return ticked_; }

  // The standing pose the robot starts in: feet below the hips (plus the motion's foot
  // offsets), hips at the motion's hip heights.
  static model::JointVector standing_pose(const model::RobotModel& model, const motion::MotionParams& motion);

 private:
  const model::RobotModel& model_;
  Setup start_;   // as constructed or set: what reset() returns to
  Setup setup_;
  sim::World world_;
  control::Controller controller_;
  OnboardSensing sensing_;
  actuate::ActuatorModel actuators_;
  control::Measurement measurement_;
  control::JointCommand command_;
  model::JointVector stand_pose_;
  double last_tick_s_ = 0.0;
  double last_sense_s_ = 0.0, next_sense_s_ = 0.0;
  double next_tick_s_ = 0.0;
  bool controller_started_ = false;
  bool ticked_ = false;
  FallCheck fall_;
  double fall_time_s_ = -1.0;
  std::optional<motion::Command> command_override_;
  std::size_t next_change_ = 0;   // the first of setup_.changes not yet begun
  // With a gait family: where on it the robot runs (GaitFamily::pick), none before the
  // first tick. One blend at a time, each starting at LF's touch-down.
  std::optional<double> family_position_;
  std::string family_member_;
  bool family_switching_ = false;   // the blend under way changes the gait class
  void follow_family(double dt);
  CommandProfile profile_;        // the command profile in effect, from command_origin_s_
  double command_origin_s_ = 0.0;
};

}  // namespace pronk::rollout
