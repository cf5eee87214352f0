#include "rollout/simulation.h"

#include <algorithm>
#include <stdexcept>

#include "control/leg_control.h"
#include "gait/legs.h"

namespace pronk::rollout {

sim::WorldSettings world_settings(const Setup& s) {
  sim::WorldSettings w;
  w.engine = s.simulation.engine;
  w.time_step_s = s.simulation.time_step_s;
  w.ground_friction = s.simulation.ground_friction;
  return w;
}

namespace {

const Setup& checked(const Setup& s) {
  const auto errors = s.validate();
  if (!errors.empty()) throw std::invalid_argument(param::join_messages(errors));
  return s;
}


// The settling stand: each joint holds the standing pose with the actuators' PD, on top
// of the torque that carries the leg's share of the body's weight (the stance force of a
// static stand, tau = -J^T F, and the leg's own gravity). Without that feed-forward the
// PD sags until its error carries the weight: 3 cm on StarlETH's soft knees, and on a
// low-friction floor the sagging legs splay and slide, so the gait started from a
// crouch on slipping feet (and the estimator from a tilt it took for real).
control::JointCommand settle_command(const model::RobotModel& model, const model::JointVector& stand,
                                     const control::Measurement& m, const control::LegControlParams& legs) {
  control::JointCommand c;
  const Eigen::Matrix3d R = m.base_orientation.toRotationMatrix();
  const Eigen::Vector3d gravity_base = R.transpose() * Eigen::Vector3d(0, 0, -9.81);
  // The weight shared between the fore and hind pairs as the centre of mass lies between
  // their feet (a static stand's moment balance), split evenly left and right.
  std::array<double, model::kNumLegs> foot_x{};
  for (int leg = 0; leg < model::kNumLegs; ++leg)
    foot_x[leg] = model.foot_position(leg, stand.segment<3>(3 * leg)).x();
  const double fore_x = 0.5 * (foot_x[0] + foot_x[1]), hind_x = 0.5 * (foot_x[2] + foot_x[3]);
  const double com_x = model.com(stand).x();
  const double fore_share = fore_x > hind_x ? std::clamp((com_x - hind_x) / (fore_x - hind_x), 0.0, 1.0) : 0.5;
  const double weight = model.total_mass() * 9.81;
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const model::LegJoints q = m.q.segment<3>(3 * leg);
    const double share = 0.5 * (gait::is_fore(leg) ? fore_share : 1.0 - fore_share);
    const model::LegFrames frames = model.leg_frames(leg, q);
    control::command_support_leg(leg, q, model.foot_jacobian(leg, frames), R, Eigen::Vector3d(0, 0, share * weight),
                                 model.gravity_torques(leg, frames, gravity_base), c);
    c.q_des.segment<3>(3 * leg) = stand.segment<3>(3 * leg);
    c.kp.segment<3>(3 * leg) = legs.kp();
    c.kd.segment<3>(3 * leg) = legs.kd();
  }
  return c;
}

}  // namespace

model::JointVector Simulation::standing_pose(const model::RobotModel& model, const motion::MotionParams& motion) {
  model::JointVector q;
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const auto& L = model.leg(leg);
    const double h = gait::is_fore(leg) ? motion.hip_height_fore_m : motion.hip_height_hind_m;
    // Below the thigh: beside the hip by the HFE's lateral offset (0 for StarlETH).
    const model::Vec3 foot = L.hip + model::Vec3(motion.foot_offset_x_m[leg], motion.foot_offset_y_m[leg] + L.lateral_offset_m,
                                                 -(h - L.foot_radius_m));
    q.segment<3>(3 * leg) = model.inverse_kinematics(leg, foot);
  }
  return q;
}

Simulation::Simulation(const model::RobotModel& model, const Setup& setup, control::ForceSolverKind solver)
    : Simulation(model, setup, model, world_settings(setup), solver) {}

Simulation::Simulation(const model::RobotModel& model, const Setup& setup, const model::RobotModel& physical,
                       const sim::WorldSettings& world_settings, control::ForceSolverKind solver)
    : model_(model),
      start_(checked(setup)),
      setup_(setup),
      world_(physical, world_settings),
      controller_(model, setup.gait, setup.motion, setup.control, solver),
      sensing_(model, setup.simulation.sensor, setup.simulation.estimator,
               static_cast<std::uint64_t>(setup.simulation.seed), setup.simulation.state_estimator >= 0.5),
      actuators_(actuate::ActuatorLimits::of(model), setup.simulation.actuator, setup.simulation.time_step_s) {
  reset();
}

void Simulation::reset() {
  if (setup_ != start_) {   // back from gait changes
    setup_ = start_;
    controller_.set_gait(setup_.gait);
    controller_.set_motion(setup_.motion);
    controller_.set_params(setup_.control);
  }
  next_change_ = 0;
  family_position_.reset();
  family_member_.clear();
  family_switching_ = false;
  command_origin_s_ = 0.0;
  profile_ = setup_.command;
  stand_pose_ = standing_pose(model_, setup_.motion);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Hips at the mean planned height, feet just on the ground.
  pose.translation().z() = 0.5 * (setup_.motion.hip_height_fore_m + setup_.motion.hip_height_hind_m);
  world_.reset(pose, stand_pose_);
  sensing_.reset(world_.state());
  last_sense_s_ = next_sense_s_ = 0.0;
  controller_.reset();
  actuators_.reset();
  controller_started_ = false;
  last_tick_s_ = next_tick_s_ = 0.0;
  fall_ = {};
  fall_time_s_ = -1.0;
  ticked_ = false;
}

motion::Command Simulation::command() const {
  if (command_override_) return *command_override_;
  return profile_.at(std::max(0.0, gait_time_s() - command_origin_s_), setup_.gait.cycle_fore_s);
}

void Simulation::begin_transition(const GaitChange& change) {
  Setup target = setup_;
  target.gait = change.gait;
  target.motion = change.motion;
  target.control = change.control;
  target.command = change.command;
  checked(target);
  controller_.begin_transition(change.gait, change.motion, change.control, change.strides,
                               motion::TransitionStart::NextStride, change.rephase);
  // The speeds ramp from what is commanded now to the new gait's over the blend, which
  // begins at the next LF touch-down: until then the command holds.
  const gait::GaitClock& clock = controller_.motion_generator().clock();
  const double to_next_stride = (1.0 - clock.fore_phase()) * clock.params().cycle_fore_s;
  const double now = profile_.at(std::max(0.0, gait_time_s() - command_origin_s_), setup_.gait.cycle_fore_s).forward_mps;
  profile_ = change.command;
  profile_.forward_start_mps = now;
  profile_.ramp_strides = change.strides;
  command_origin_s_ = std::max(0.0, gait_time_s()) + to_next_stride;
  setup_ = target;
}

void Simulation::follow_family(double dt) {
  const gait::GaitClock& clock = controller_.motion_generator().clock();
  if (clock.pending() || clock.in_transition()) {   // one blend at a time
    // While the gait class changes the command waits: a static walk's stride takes 1.8-2.5 s,
    // and a ramp that went on through the wait for LF's touch-down and the blend would
    // drive the old gait well past the speed it was picked for.
    if (family_switching_) command_origin_s_ += dt;
    return;
  }
  family_switching_ = false;
  const double position = setup_.family.position(command().forward_mps, family_position_);
  if (family_position_ && std::abs(position - *family_position_) < kFamilyRetarget) return;
  const FamilyPick pick = setup_.family.at(position);
  family_member_ = pick.name;
  family_position_ = position;
  if (pick.gait == setup_.gait && pick.motion == setup_.motion && pick.control == setup_.control) return;
  family_switching_ = gait::classify(pick.gait) != gait::classify(setup_.gait);
  controller_.begin_transition(pick.gait, pick.motion, pick.control, setup_.family.blend_strides,
                               motion::TransitionStart::NextStride, gait::Rephase::LeastMovement);
  setup_.gait = pick.gait;
  setup_.motion = pick.motion;
  setup_.control = pick.control;
}

void Simulation::set_setup(const Setup& setup) {
  checked(setup);
  start_ = setup;
  if (!(setup.command == setup_.command)) {   // an edited command acts at once, from the gait's start
    profile_ = setup.command;
    command_origin_s_ = 0.0;
  }
  controller_.set_gait(setup.gait);
  controller_.set_motion(setup.motion);
  controller_.set_params(setup.control);
  sensing_.set_noise(setup.simulation.sensor);
  actuators_.set_params(setup.simulation.actuator);
  setup_ = setup;
}

void Simulation::step() {
  ticked_ = false;
  const double t = world_.time();
  // The robot senses at the controller's rate from the start, so the estimator has
  // settled with the robot when the gait begins.
  if (t >= next_sense_s_ - 1e-9) {
    measurement_ = sensing_.measure(world_.state(), t - last_sense_s_);
    last_sense_s_ = t;
    next_sense_s_ += controller_.period_s();
  }
  if (!walking()) {
    // Settling: the joints hold the standing pose in the actuators' position mode,
    // carrying the weight with a feed-forward torque.
    command_ = settle_command(model_, stand_pose_, measurement_, setup_.control.legs);
  } else if (!controller_started_ || t >= next_tick_s_ - 1e-9) {
    while (next_change_ < setup_.changes.size() && gait_time_s() >= setup_.changes[next_change_].at_s - 1e-9)
      begin_transition(setup_.changes[next_change_++]);
    // With a 1 ms physics step a 400 Hz controller ticks every 2 or 3 steps; its dt is
    // the real time since the last tick, so the gait clock never drifts.
    const double dt = controller_started_ ? t - last_tick_s_ : 0.0;
    if (!setup_.family.empty()) follow_family(dt);
    command_ = controller_.update(dt, measurement_, command());
    last_tick_s_ = t;
    next_tick_s_ = (controller_started_ ? next_tick_s_ : t) + controller_.period_s();
    controller_started_ = true;
    ticked_ = true;
  }
  const sim::RobotState& s = world_.state();
  world_.set_joint_torques(actuators_.step(command_, s.q, s.dq));
  world_.step();
  if (!fall_.fell) {
    fall_ = check_fall(world_.state(), model_.figures().fall_height_m);
    if (fall_.fell) fall_time_s_ = world_.time();
  }
}

}  // namespace pronk::rollout
