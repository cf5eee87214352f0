#include "motion/motion_generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "motion/com_target.h"
#include "motion/foot_placement.h"
#include "motion/swing_trajectory.h"

namespace pronk::motion {
namespace {

// The stumble reflex (MotionParams::stumble_lift_m) starts on a swing contact while the
// plan has the foot this high above its lift-off, between these swing phases (earlier
// the foot is still leaving the ground; after MotionParams::stumble_phase_max a contact
// is an early touch-down), and lifts over this share of the swing.
constexpr double kStumbleClearanceM = 0.02;
constexpr double kStumblePhaseMin = 0.25;   // before: the foot is still leaving the ground
constexpr double kStumbleRise = 0.2;
constexpr double kStumbleRetractM = 0.03;
// stumble_lag_m's trigger wants the lag on this many ticks in a row: a foot against a
// riser falls further behind on every tick, while the estimate's noise (1 cm white on the
// base position in the stress suite) puts a tracking foot 2-4 cm behind on single ticks.
constexpr int kStumbleHeldBackTicks = 3;

void throw_if_invalid(const MotionParams& p) {
  const auto errors = p.validate();
  if (!errors.empty()) throw std::invalid_argument(param::join_messages(errors));
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

Eigen::Matrix3d yaw_matrix(double yaw) { return Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix(); }

}  // namespace

double heading_of(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Vec3::UnitX();
  return std::atan2(x.y(), x.x());
}

MotionGenerator::MotionGenerator(const gait::ApsParams& gait, const MotionParams& motion, const LegGeometry& geometry)
    : clock_(gait), params_(motion), geometry_(geometry) {
  throw_if_invalid(motion);
  hip_heights_ = HipHeights(params_);
  set_swing_heights();
}

void MotionGenerator::set_swing_heights() {
  swing_height_ = SwingHeightCurve(params_.swing_apex_m, params_.swing_apex_phase);
  swing_height_hind_ = SwingHeightCurve(params_.swing_apex_hind_scale * params_.swing_apex_m,
                                        std::clamp(params_.swing_apex_phase + params_.swing_apex_phase_hind_shift, 0.1, 0.9));
}

void MotionGenerator::reset() { started_ = false; }

void MotionGenerator::set_gait(const gait::ApsParams& gait) {
  clock_.set_params(gait);
  follower_.drop_pending();
}

void MotionGenerator::set_motion(const MotionParams& motion) {
  throw_if_invalid(motion);
  follower_.drop_blend();
  apply_motion(motion);
}

void MotionGenerator::apply_motion(const MotionParams& motion) {
  params_ = motion;
  hip_heights_ = HipHeights(params_);
  set_swing_heights();
}

void MotionGenerator::begin_transition(const gait::ApsParams& gait, const MotionParams& motion, double strides,
                                       TransitionStart start, gait::Rephase how) {
  throw_if_invalid(motion);
  // Both throw before anything changed.
  if (start == TransitionStart::NextStride) {
    clock_.begin_transition_at_next_stride(gait, strides, how);
    follower_.begin_at_next_stride(motion);
  } else {
    clock_.begin_transition(gait, strides, how);
    follower_.begin_now(params_, motion);
  }
  follow_transition();
}

void MotionGenerator::follow_transition() {
  if (const auto motion = follower_.follow(params_, clock_)) apply_motion(*motion);
}

void MotionGenerator::start(const MeasuredState& s) {
  clock_.reset();   // ends a transition at its target
  follow_transition();
  heading_ = heading_of(s.base_orientation);
  speed_error_integral_.setZero();
  brake_start_s_ = -1.0;
  const gait::GaitState g = clock_.state();
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    LegMemory& m = legs_[leg];
    m.state = g.legs[leg].state;
    m.contact = s.foot_contact[leg];
    m.liftoff = m.foothold = s.foot_position[leg];
    m.swing_start_phase = m.state == gait::LegState::Swing ? g.legs[leg].phase : 0.0;
  }
  started_ = true;
}

bool MotionGenerator::held_back(int leg, const MeasuredState& s) const {
  if (!(params_.stumble_lag_m > 0.0)) return false;
  const Vec3 forward = yaw_matrix(heading_of(s.base_orientation)) * Vec3::UnitX();
  return (plan_.legs[leg].foot_position - s.foot_position[leg]).dot(forward) > params_.stumble_lag_m;
}

const MotionPlan& MotionGenerator::update(double dt, const MeasuredState& s, const Command& c) {
  if (!started_) {
    start(s);
  } else {
    clock_.advance(dt);
    follow_transition();
    heading_ = wrap_angle(heading_ + c.yaw_rate_radps * dt);
  }
  const gait::GaitState g = clock_.state();
  plan_.time_s = g.time_s;
  plan_.gait = g;

  // What changed since the last tick: a lift-off records where the foot left the ground; a
  // touch-down (planned, or measured later in a planned stance) records the foothold.
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    const gait::LegSchedule& ls = g.legs[leg];
    LegMemory& m = legs_[leg];
    const bool lagging = ls.state == gait::LegState::Swing && m.state == gait::LegState::Swing && held_back(leg, s);
    m.held_back_ticks = lagging ? m.held_back_ticks + 1 : 0;
    if (ls.state == gait::LegState::Swing && m.state == gait::LegState::Stance) {
      m.liftoff = s.foot_position[leg];
      m.swing_start_phase = ls.phase;
      m.stumble_phase = -1.0;
      m.release_phase = -1.0;
      m.planned_clearance_m = 0.0;
    } else if (ls.state == gait::LegState::Swing && (s.foot_contact[leg] || m.held_back_ticks >= kStumbleHeldBackTicks) && m.stumble_phase < 0.0 &&
               m.planned_clearance_m > kStumbleClearanceM && ls.phase > kStumblePhaseMin && ls.phase < params_.stumble_phase_max &&
               params_.stumble_lift_m > 0.0) {
      // A contact where the plan had the foot in the air, or a foot that cannot follow its
      // plan: the foot ran into something.
      m.stumble_phase = ls.phase;
      m.stumble_foot = s.foot_position[leg];
      brake_start_s_ = g.time_s;
    } else if (ls.state == gait::LegState::Stance && m.state == gait::LegState::Swing) {
      // Without contact yet (a late touch-down) hold the target the swing aimed at; the
      // measured foothold replaces it when the contact comes.
      m.foothold = s.foot_contact[leg] ? s.foot_position[leg] : plan_.legs[leg].touchdown_target;
    } else if (ls.state == gait::LegState::Stance && s.foot_contact[leg] && !m.contact) {
      m.foothold = s.foot_position[leg];
    }
    if (ls.state == gait::LegState::Swing && m.stumble_phase >= 0.0 && m.release_phase < 0.0 &&
        params_.stumble_release > 0.0 && ls.phase > m.stumble_phase &&
        s.foot_position[leg].z() >= m.stumble_foot.z() + params_.stumble_release * params_.stumble_lift_m)
      m.release_phase = ls.phase;
    m.state = ls.state;
    m.contact = s.foot_contact[leg];
  }

  const double measured_heading = heading_of(s.base_orientation);
  // The integral sees the command itself: a reflex's brief braking is not a speed offset.
  integrate_speed_error(dt, s, c, measured_heading);
  const Command cb = braked(c, g.time_s);
  for (int leg = 0; leg < gait::kNumLegs; ++leg) plan_leg(leg, s, cb, measured_heading);

  // The ground under the robot: the feet's last footholds (a swing leg's is where it lifted
  // off), down by the foot radius.
  double ground = 0.0;
  for (int leg = 0; leg < gait::kNumLegs; ++leg)
    ground += legs_[leg].state == gait::LegState::Stance ? legs_[leg].foothold.z() : legs_[leg].liftoff.z();
  ground = ground / gait::kNumLegs - geometry_.foot_radius_m;

  const auto& aps = clock_.params();
  const BodyHeightPitch h = hip_heights_.at(g.fore_phase, g.hind_phase, 1.0 / aps.cycle_fore_s,
                                            1.0 / aps.cycle_hind_s, geometry_.hip_spacing_m());
  std::array<Vec3, gait::kNumLegs> feet;
  std::array<double, gait::kNumLegs> weights;
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    feet[leg] = plan_.legs[leg].foot_position;
    weights[leg] = plan_.legs[leg].com_weight;
  }
  const Eigen::Vector2d com = com_target(feet, weights);

  BodyPlan& b = plan_.body;
  b.ground_z = ground;
  b.hip_height_fore_m = h.hip_height_fore_m;
  b.hip_height_hind_m = h.hip_height_hind_m;
  b.heading_rad = heading_;
  b.pitch_rad = h.pitch_rad;
  b.position = {com.x(), com.y(), ground + h.height_m - geometry_.mean_hip_z_m()};
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(heading_, Vec3::UnitZ()) *
                                     Eigen::AngleAxisd(h.pitch_rad, Vec3::UnitY()));
  b.orientation.normalize();
  // The command is in the robot's own heading frame: "forward" is where it faces.
  const Vec3 v_cmd = yaw_matrix(measured_heading) * Vec3(cb.forward_mps, cb.lateral_mps, 0.0);
  b.linear_velocity = {v_cmd.x(), v_cmd.y(), h.height_rate_mps};
  b.angular_velocity = c.yaw_rate_radps * Vec3::UnitZ() + h.pitch_rate_radps * (yaw_matrix(heading_) * Vec3::UnitY());
  return plan_;
}

Command MotionGenerator::braked(const Command& c, double t) const {
  const double window = params_.stumble_brake_s;
  if (!(params_.stumble_brake > 0.0) || brake_start_s_ < 0.0 || t - brake_start_s_ >= window) return c;
  const double keep = 1.0 - params_.stumble_brake * (1.0 - (t - brake_start_s_) / window);
  Command out = c;
  out.forward_mps *= keep;
  out.lateral_mps *= keep;
  return out;
}

void MotionGenerator::integrate_speed_error(double dt, const MeasuredState& s, const Command& c, double measured_heading) {
  const double k = params_.placement_integral_gain;
  if (!(k > 0.0)) {
    speed_error_integral_.setZero();
    return;
  }
  // Not on the first tick after a start: dt is not a tick's length then.
  if (plan_.time_s > 0.0) {
    const Vec3 v = yaw_matrix(measured_heading).transpose() * s.base_linear_velocity;
    speed_error_integral_ += dt * Eigen::Vector2d(v.x() - c.forward_mps, v.y() - c.lateral_mps);
  }
  const double k_lateral = k * params_.placement_integral_lateral_share;
  const Eigen::Vector2d limit(kPlacementIntegralLimit / k, k_lateral > 0.0 ? kPlacementIntegralLimit / k_lateral : 0.0);
  speed_error_integral_ = speed_error_integral_.cwiseMax(-limit).cwiseMin(limit);
}

void MotionGenerator::plan_leg(int leg, const MeasuredState& s, const Command& c, double measured_heading) {
  const gait::LegSchedule& ls = plan_.gait.legs[leg];
  const LegMemory& m = legs_[leg];
  LegPlan& lp = plan_.legs[leg];
  lp.state = ls.state;
  lp.phase = ls.phase;
  lp.schedule = ls;
  lp.liftoff_position = m.liftoff;
  lp.com_weight = com_weight(ls.state, ls.phase, params_);
  if (ls.state == gait::LegState::Stance) {
    lp.foot_position = m.foothold;
    lp.foot_velocity.setZero();
    lp.touchdown_target = m.foothold;
    lp.reach_limited = false;
    return;
  }

  const Eigen::Matrix3d rot = s.base_orientation.toRotationMatrix();
  const Vec3 r_hip = rot * geometry_.hip[leg];
  const Vec3 v_hip = s.base_linear_velocity + s.base_angular_velocity.cross(r_hip);
  const Eigen::Matrix3d yaw = yaw_matrix(measured_heading);
  const Vec3 v_des = yaw * Vec3(c.forward_mps, c.lateral_mps, 0.0);
  const Vec3 v_des_hip = v_des + Vec3(0.0, 0.0, c.yaw_rate_radps).cross(r_hip);

  PlacementInput in;
  in.hip = s.base_position + r_hip;
  in.reach_centre = s.base_position + rot * geometry_.reach_centre[leg];
  in.max_reach_m = geometry_.max_reach_m[leg];
  in.velocity = 0.5 * (v_hip + s.base_linear_velocity).head<2>();
  in.desired_velocity = 0.5 * (v_des_hip + v_des).head<2>();
  in.desired_hip_velocity = v_des_hip.head<2>();
  in.speed_error_integral = speed_error_integral_;
  in.heading_rad = measured_heading;
  in.ground_z = m.liftoff.z();   // the terrain is not perceived: assume it continues level
  in.stance_duration_s = ls.stance_duration_s;
  // The default foothold is below the thigh, beside the hip by the HFE's lateral offset.
  in.offset = {params_.foot_offset_x_m[leg], params_.foot_offset_y_m[leg] + geometry_.lateral_offset_m[leg]};
  const Placement placement = place_foot(in, params_);

  // The swing runs over what is left of it from where it began here (normally phase ~0;
  // later after a reset mid-swing or a live parameter change).
  const double remaining = 1.0 - m.swing_start_phase;
  SwingInput sw;
  sw.liftoff = m.liftoff;
  sw.target = placement.target;
  sw.target_velocity = {v_hip.x(), v_hip.y(), 0.0};   // the target rides along with the hip
  sw.heading_rad = measured_heading;
  sw.phase = remaining > 0.0 ? (ls.phase - m.swing_start_phase) / remaining : 1.0;
  sw.phase_rate = remaining > 0.0 ? 1.0 / (ls.swing_duration_s * remaining) : 0.0;
  FootPoint foot = swing_foot(sw, params_, gait::is_fore(leg) ? swing_height_ : swing_height_hind_);
  legs_[leg].planned_clearance_m = foot.position.z() - m.liftoff.z();
  if (m.stumble_phase >= 0.0) {
    // The reflex lift rises within kStumbleRise of the swing and goes as the swing ends,
    // so the touch-down comes as planned, on whatever the foot met.
    const double rise_end = std::min(1.0, m.stumble_phase + kStumbleRise);
    const double fall_start = std::max(rise_end, 0.8);
    const double up = blend(ls.phase, m.stumble_phase, rise_end), down = 1.0 - blend(ls.phase, fall_start, 1.0);
    const double rate = 1.0 / ls.swing_duration_s;
    const double dup = blend_derivative(ls.phase, m.stumble_phase, rise_end) * rate;
    const double ddown = -blend_derivative(ls.phase, fall_start, 1.0) * rate;
    foot.position.z() += params_.stumble_lift_m * up * down;
    foot.velocity.z() += params_.stumble_lift_m * (dup * down + up * ddown);
    // While it rises the foot steps back from what it met and holds there: pressed
    // against a riser it could not slide up it. Then it swings on to its target, from the
    // lift's end or from its release (MotionParams::stumble_release) if that came first.
    const double hold_start = m.release_phase >= 0.0 ? std::min(rise_end, m.release_phase) : rise_end;
    const double hold_end = std::min(1.0, hold_start + params_.stumble_resume);
    const double hold = 1.0 - blend(ls.phase, hold_start, hold_end);
    const double dhold = -blend_derivative(ls.phase, hold_start, hold_end) * rate;
    const Vec3 back = m.stumble_foot - kStumbleRetractM * (yaw_matrix(measured_heading) * Vec3::UnitX());
    for (int k = 0; k < 2; ++k) {
      const double planned = foot.position[k];
      foot.position[k] = hold * back[k] + (1.0 - hold) * planned;
      foot.velocity[k] = (1.0 - hold) * foot.velocity[k] + dhold * (back[k] - planned);
    }
  }
  lp.foot_position = foot.position;
  lp.foot_velocity = foot.velocity;
  lp.touchdown_target = placement.target;
  lp.reach_limited = placement.reach_limited;
}

}  // namespace pronk::motion
