#include "control/controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motion/leg_geometry.h"

namespace pronk::control {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

motion::MeasuredState motion_input(const Measurement& m, const std::array<model::LegFrames, 4>& frames) {
  motion::MeasuredState s;
  s.base_position = m.base_position;
  s.base_orientation = m.base_orientation;
  s.base_linear_velocity = m.base_linear_velocity;
  s.base_angular_velocity = m.base_angular_velocity;
  const Eigen::Matrix3d R = m.base_orientation.toRotationMatrix();
  for (int leg = 0; leg < 4; ++leg) {
    s.foot_position[leg] = m.base_position + R * frames[leg][3].translation();
    s.foot_contact[leg] = m.foot_contact[leg];
  }
  return s;
}

// Half the robot's weight as the integral's largest force, at half the hips' spacing
// for its torques (control/load_integral.h).
LoadIntegralLimits load_limits(const model::RobotModel& model) {
  double half_length = 0.0, half_width = 0.0;
  for (int leg = 0; leg < 4; ++leg) {
    half_length = std::max(half_length, std::abs(model.leg(leg).hip.x()));
    half_width = std::max(half_width, std::abs(model.leg(leg).hip.y()));
  }
  const double force = 0.5 * model.total_mass() * kGravity.norm();
  return {force, force * half_width, force * half_length};
}

ControllerParams checked(const ControllerParams& p) {
  const auto errors = p.validate();
  if (!errors.empty()) throw std::invalid_argument(param::join_messages(errors));
  return p;
}

}  // namespace

std::vector<param::FieldError> ControllerParams::validate(std::string_view prefix) const {
  std::vector<param::FieldError> errors;
  param::check_ranges(*this, prefix, errors);
  return errors;
}

Controller::Controller(const model::RobotModel& model, const gait::ApsParams& gait,
                       const motion::MotionParams& motion, const ControllerParams& params, ForceSolverKind solver)
    : model_(model),
      params_(checked(params)),
      motion_(gait, motion, motion::LegGeometry::from_model(model)),
      contact_(params.contact),
      load_limits_(load_limits(model)),
      solver_(make_force_solver(solver)) {}

void Controller::reset() {
  motion_.reset();
  contact_.reset();
  joined_.fill(false);
  slippery_left_s_ = 0.0;
  position_filter_.reset();
  load_integral_.reset();
  tick_ = {};
}

void Controller::set_params(const ControllerParams& params) {
  checked(params);
  follower_.drop_blend();
  apply_params(params);
}

void Controller::apply_params(const ControllerParams& params) {
  params_ = params;
  contact_.set_params(params_.contact);
}

void Controller::begin_transition(const gait::ApsParams& gait, const motion::MotionParams& motion,
                                  const ControllerParams& params, double strides, motion::TransitionStart start,
                                  gait::Rephase how) {
  checked(params);
  motion_.begin_transition(gait, motion, strides, start, how);   // throws before anything changed
  if (start == motion::TransitionStart::NextStride)
    follower_.begin_at_next_stride(params);
  else
    follower_.begin_now(params_, params);
}

const JointCommand& Controller::update(double dt, const Measurement& sensed, const motion::Command& command) {
  const double tau = params_.base_position_filter_s;
  const Eigen::Vector3d& position = position_filter_.update(sensed.base_position, sensed.base_linear_velocity, dt, tau);
  if (tau > 0.0) {
    filtered_ = sensed;
    filtered_.base_position = position;
  }
  const Measurement& m = tau > 0.0 ? filtered_ : sensed;
  tick_.base_position = m.base_position;
  const Eigen::Matrix3d R = m.base_orientation.toRotationMatrix();
  // The measured joints' forward kinematics, once per leg for everything below.
  std::array<model::LegFrames, 4> frames;
  for (int leg = 0; leg < 4; ++leg) frames[leg] = model_.leg_frames(leg, m.q.segment<3>(3 * leg));
  const motion::MotionPlan& plan = motion_.update(dt, motion_input(m, frames), command);
  tick_.plan = plan;
  // The gains follow the gait clock's transition, and are the target's once it ended.
  if (const auto params = follower_.follow(params_, motion_.clock())) apply_params(*params);

  // Where each foot is and how fast it moves (world), from the measured joints.
  std::array<Eigen::Vector3d, 4> foot_world, foot_velocity;
  std::array<Eigen::Matrix3d, 4> J;
  std::array<Eigen::Vector3d, 4> gravity_torque;
  const Eigen::Vector3d gravity_base = R.transpose() * kGravity;
  std::array<LegContactInput, 4> contact_in;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d p = R * frames[leg][3].translation();
    J[leg] = model_.foot_jacobian(leg, frames[leg]);
    foot_world[leg] = m.base_position + p;
    foot_velocity[leg] = m.base_linear_velocity + m.base_angular_velocity.cross(p) +
                         R * (J[leg] * m.dq.segment<3>(3 * leg));
    gravity_torque[leg] = model_.gravity_torques(leg, frames[leg], gravity_base);
    const auto& lp = plan.legs[leg];
    const bool planned_stance = lp.state == gait::LegState::Stance;
    joined_[leg] = joined_[leg] || planned_stance;
    contact_in[leg] = {planned_stance || !joined_[leg], lp.phase, m.foot_contact[leg],
                       foot_velocity[leg].head<2>().norm()};
  }
  const std::array<LegContactState, 4> previous = tick_.contact;
  tick_.contact = contact_.update(contact_in);
  // A slip counts for the ground once it lasts two ticks: a landing foot still moving for
  // the tick of its touch-down is no evidence of slippery ground.
  slippery_left_s_ = std::max(0.0, slippery_left_s_ - dt);
  for (int leg = 0; leg < 4; ++leg)
    if (tick_.contact[leg].role == LegRole::Slipping && previous[leg].role == LegRole::Slipping)
      slippery_left_s_ = params_.force.slippery_memory_s;

  // Virtual model: the body wrench that tracks the planned body motion.
  BodyMotion desired{plan.body.position, plan.body.orientation, plan.body.linear_velocity,
                     plan.body.angular_velocity};
  BodyMotion measured{m.base_position, m.base_orientation, m.base_linear_velocity, m.base_angular_velocity};
  const Eigen::Vector3d base_com = m.base_position + R * model_.base().com;
  const Eigen::Vector3d com_offset = R * (model_.com(frames) - model_.base().com);
  int supporting = 0;
  for (const auto& c : tick_.contact) supporting += c.role == LegRole::Support;
  tick_.load_integral =
      load_integral_.update(posture_error(desired, measured), dt, motion_.gait().cycle_fore_s, supporting,
                            params_.vmc, load_limits_);
  tick_.wrench =
      virtual_model(params_.vmc, desired, measured, model_.total_mass(), kGravity, com_offset, tick_.load_integral);

  // Force distribution over the support legs.
  const ForceDistributionParams& fp = params_.force;
  ForceDistributionProblem problem;
  problem.force_desired = tick_.wrench.force;
  problem.torque_desired = tick_.wrench.torque;
  problem.s_diag << fp.s_force_x, fp.s_force_y, fp.s_force_z, fp.s_torque_x, fp.s_torque_y, fp.s_torque_z;
  problem.w_diag = Eigen::Vector3d::Constant(fp.w_regularization);
  std::array<int, 4> slot;
  slot.fill(-1);
  for (int leg = 0; leg < 4; ++leg) {
    const LegRole role = tick_.contact[leg].role;
    if (role != LegRole::Support && role != LegRole::Slipping) continue;
    StanceFoot foot;
    foot.r = foot_world[leg] - base_com;
    const double ground_mu = slippery_left_s_ > 0.0
                                 ? std::min(fp.friction_coefficient, fp.slippery_friction_coefficient)
                                 : fp.friction_coefficient;
    foot.mu = role == LegRole::Slipping ? std::min(ground_mu, fp.slip_friction_coefficient) : ground_mu;
    foot.f_min = fp.min_normal_force_n;
    if (fp.use_torque_limits >= 0.5)
      foot.torque_limits = support_torque_limits(model_, leg, params_.legs, R * J[leg], gravity_torque[leg]);
    slot[leg] = problem.add_foot(foot);
  }
  tick_.forces = solver_->solve(problem);

  // Leg control.
  JointCommand& c = tick_.command;
  for (int leg = 0; leg < 4; ++leg) {
    const model::LegJoints q = m.q.segment<3>(3 * leg);
    if (slot[leg] >= 0) {
      tick_.foot_force[leg] = tick_.forces.forces[slot[leg]];
      command_support_leg(leg, q, J[leg], R, tick_.foot_force[leg], gravity_torque[leg], c);
      continue;
    }
    tick_.foot_force[leg].setZero();
    const auto& lp = plan.legs[leg];
    Eigen::Vector3d target = lp.foot_position;
    // A late touch-down reaches below the planned foothold until it finds the ground.
    target.z() -= tick_.contact[leg].search_depth_m;
    const Eigen::Vector3d rel = target - m.base_position;
    const Eigen::Vector3d rel_velocity =
        lp.foot_velocity - m.base_linear_velocity - m.base_angular_velocity.cross(rel);
    command_position_leg(model_, leg, q, R.transpose() * rel, R.transpose() * rel_velocity, gravity_torque[leg],
                         params_.legs, c);
  }
  return c;
}

}  // namespace pronk::control
