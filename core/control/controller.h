#pragma once
// Controller: one control tick of the model-based locomotion controller (Fig. 1 of the
// paper), tying the gait schedule and motion generator to virtual model control, the
// force distribution QP, leg control and the contact state machine:
//
//   measurement -> MotionGenerator (plan) -> virtual_model (body wrench)
//     -> force distribution (support-foot forces) -> leg control -> JointCommand
//
// It reads a Measurement (what the robot's sensors give: base pose and twist, joint
// angles and speeds, foot contact flags), so noise can be added in front of it.
#include <array>
#include <memory>
#include <optional>

#include "control/contact_state.h"
#include "control/controller_params.h"
#include "control/force_distribution.h"
#include "control/joint_command.h"
#include "control/load_integral.h"
#include "control/position_filter.h"
#include "gait/aps.h"
#include "gait/transition_follower.h"
#include "model/robot_model.h"
#include "motion/motion_generator.h"

namespace pronk::control {

struct Measurement {
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();   // world
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();  // world
  JointVector q = JointVector::Zero();
  JointVector dq = JointVector::Zero();
  std::array<bool, 4> foot_contact{};
};

// What one tick decided, for plots, cost terms and tests.
struct ControlTick {
  // The measured base position this tick acted on: the measurement's, through the
  // position filter when control.base_position_filter_s is on.
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
  motion::MotionPlan plan;
  BodyWrench wrench;                                   // desired (virtual model)
  PostureError load_integral;                          // what the ki gains multiplied
  ForceDistributionResult forces;                      // of the support legs, in order
  std::array<LegContactState, 4> contact{};
  std::array<Eigen::Vector3d, 4> foot_force = {};      // desired ground reaction per leg (world)
  JointCommand command;
};

class Controller {
 public:
  // Throws std::invalid_argument listing the bad fields if a parameter set is invalid.
  Controller(const model::RobotModel& model, const gait::ApsParams& gait, const motion::MotionParams& motion,
             const ControllerParams& params, ForceSolverKind solver = ForceSolverKind::ActiveSet);

  // The gait starts over at the next tick (LF touches down).
  void reset();
  // One control tick, `dt` after the previous one.
  const JointCommand& update(double dt, const Measurement& m, const motion::Command& command);

  // Live parameter changes (the GUI): effective from the next tick, no jump in the phase.
  void set_gait(const gait::ApsParams& gait) {
    motion_.set_gait(gait);
    follower_.drop_pending();
  }
  void set_motion(const motion::MotionParams& motion) { motion_.set_motion(motion); }
  void set_params(const ControllerParams& params);
  // A gait transition while running (gait/transition.h): over `strides` fore cycles the
  // gait pattern, the motion and the controller parameters all move to the new set by the
  // gait clock's progress. set_gait, set_motion and set_params still act at once (the
  // last two end their part of the blend). Throws std::invalid_argument and changes
  // nothing if a set is invalid.
  void begin_transition(const gait::ApsParams& gait, const motion::MotionParams& motion, const ControllerParams& params,
                        double strides, motion::TransitionStart start = motion::TransitionStart::Now,
                        gait::Rephase how = gait::Rephase::KeepLf);

  const ControllerParams& params() const { return params_; }
  const motion::MotionGenerator& motion_generator() const { return motion_; }
  const ControlTick& last() const { return tick_; }
  double period_s() const { return 1.0 / params_.control_rate_hz; }

 private:
  const model::RobotModel& model_;
  ControllerParams params_;
  gait::TransitionFollower<ControllerParams> follower_;   // the gains during a gait transition
  // set_params without ending a transition.
  void apply_params(const ControllerParams& params);
  motion::MotionGenerator motion_;
  ContactStateMachine contact_;
  // The robot starts standing: a leg joins the gait at its first planned touch-down and
  // until then stays a support leg, so a leg that the schedule has mid-swing at t = 0
  // does not leave the body unsupported (the bound's hind pair would).
  std::array<bool, 4> joined_{};
  double slippery_left_s_ = 0.0;   // time the feet still plan with the slippery cone
  PositionFilter position_filter_;
  LoadIntegral load_integral_;
  LoadIntegralLimits load_limits_;  // from the robot's weight and hip spacing
  Measurement filtered_;           // the tick's measurement with the filtered base position
  std::shared_ptr<const ForceDistributionSolver> solver_;
  ControlTick tick_;
};

}  // namespace pronk::control
