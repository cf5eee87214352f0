#pragma once
// MotionGenerator: the motion generation of Section II-A, called once per control tick.
// From the gait schedule, the measured state and the command it plans every foot (stance
// legs hold their foothold; swing legs follow the swing path from their lift-off position
// to the inverted-pendulum target) and the body (position from the CoM target and the hip
// height curves, orientation from the commanded heading and the hip pitch, and their
// rates). It remembers between ticks what one tick cannot know: the gait clock's phases,
// each leg's lift-off position and foothold, and the integrated heading. Its whole state
// is copyable (a copy continues exactly like the original), and gait and motion
// parameters can be changed between ticks without a jump in the gait phase.
#include <optional>

#include "gait/aps.h"
#include "gait/schedule.h"
#include "gait/transition_follower.h"
#include "motion/hip_heights.h"
#include "motion/leg_geometry.h"
#include "motion/motion_params.h"
#include "motion/motion_plan.h"
#include "motion/rbf.h"

namespace pronk::motion {

enum class TransitionStart { Now, NextStride };

class MotionGenerator {
 public:
  // Throws std::invalid_argument listing every bad field if a parameter set is invalid.
  MotionGenerator(const gait::ApsParams& gait, const MotionParams& motion, const LegGeometry& geometry);

  // Starts the gait over: the next update() plans t = 0, when LF touches down.
  void reset();

  // Plans the tick at `dt` seconds after the previous update(). The first update after
  // construction or reset() ignores dt and plans t = 0; it takes the heading, the
  // footholds and lift-off positions from `state` (legs that start mid-swing begin their
  // swing from where they are, at height zero).
  const MotionPlan& update(double dt, const MeasuredState& state, const Command& command);

  // Live parameter changes, effective from the next update(); see GaitClock::set_params
  // for what happens to the phases. Throw std::invalid_argument and keep the old
  // parameters if the new ones are invalid.
  // set_motion ends a motion blend under way (the gait's goes on).
  void set_gait(const gait::ApsParams& gait);
  void set_motion(const MotionParams& motion);
  // A gait transition (gait/transition.h): the clock blends to `gait` over `strides` fore
  // cycles and the motion parameters follow by the same fraction, reaching `motion` with
  // the last stride; from now, or from the next LF touch-down (GaitClock). Throws
  // std::invalid_argument and changes nothing if a set is invalid.
  void begin_transition(const gait::ApsParams& gait, const MotionParams& motion, double strides,
                        TransitionStart start = TransitionStart::Now, gait::Rephase how = gait::Rephase::KeepLf);

  const gait::ApsParams& gait() const { return clock_.params(); }
  const MotionParams& motion() const { return params_; }
  const LegGeometry& geometry() const { return geometry_; }
  const gait::GaitClock& clock() const { return clock_; }
  const MotionPlan& plan() const { return plan_; }   // of the last update()

 private:
  struct LegMemory {
    gait::LegState state = gait::LegState::Stance;   // planned state at the last tick
    bool contact = false;                             // measured contact at the last tick
    Vec3 liftoff = Vec3::Zero();
    Vec3 foothold = Vec3::Zero();
    double swing_start_phase = 0.0;   // swing phase at which this swing began here
    double stumble_phase = -1.0;      // swing phase of this swing's stumble; < 0: none
    double planned_clearance_m = 0.0; // the last plan's foot height above its lift-off
    Vec3 stumble_foot = Vec3::Zero(); // where the foot met the obstacle
    double release_phase = -1.0;      // swing phase at which it rose enough to swing on; < 0: not yet
    int held_back_ticks = 0;          // ticks in a row this swing foot lagged past stumble_lag_m
  };

  void start(const MeasuredState& state);
  // stumble_lag_m's trigger: the swing foot more than that behind the last tick's plan,
  // along the heading.
  bool held_back(int leg, const MeasuredState& state) const;
  void plan_leg(int leg, const MeasuredState& state, const Command& command, double measured_heading);
  // Adds this tick's (v - v_des) dt to the placement's integral feedback, held in its limit.
  void integrate_speed_error(double dt, const MeasuredState& state, const Command& command, double measured_heading);
  // The command less the stumble brake's share (MotionParams::stumble_brake) at gait time t.
  Command braked(const Command& command, double t) const;

  // The motion parameters at the clock's transition progress; the target once it ends.
  void follow_transition();
  // set_motion without ending a transition.
  void apply_motion(const MotionParams& motion);
  // The fore and hind pairs' swing height curves from params_.
  void set_swing_heights();

  gait::GaitClock clock_;
  MotionParams params_;
  gait::TransitionFollower<MotionParams> follower_;
  LegGeometry geometry_;
  HipHeights hip_heights_;
  SwingHeightCurve swing_height_;        // the fore feet's
  SwingHeightCurve swing_height_hind_;
  std::array<LegMemory, gait::kNumLegs> legs_{};
  double heading_ = 0.0;
  Eigen::Vector2d speed_error_integral_ = Eigen::Vector2d::Zero();   // placement_integral_gain's state
  double brake_start_s_ = -1.0;   // gait time of the last stumble; < 0: none since the start
  bool started_ = false;
  MotionPlan plan_;
};

// Yaw of the body's x axis projected on the ground.
double heading_of(const Eigen::Quaterniond& orientation);

}  // namespace pronk::motion
