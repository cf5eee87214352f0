#include "rollout/metrics.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <numeric>

#include "gait/diagram.h"
#include "gait/legs.h"
#include "rollout/attitude.h"

namespace pronk::rollout {
namespace {

// A foot that leaves the ground for less than this is bouncing, not swinging: the contact
// goes on and no new footfall is counted.
constexpr double kMinFlightOfFoot = 0.02;   // [s]
constexpr double kLoadedFootShare = 0.1;
constexpr double kMaxFrictionUse = 2.0;
constexpr double kFrictionBin = 0.005;   // 400 bins up to kMaxFrictionUse
constexpr double kFrictionPercentile = 0.95;

double wrap01(double x) { return x - std::floor(x); }
double mean_of(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Mean of phases on the unit circle, in [0, 1): touch-downs near 0 and near 1 average to 0.
double circular_mean(const std::vector<double>& phases) {
  std::complex<double> sum = 0;
  for (double p : phases) sum += std::polar(1.0, 2 * M_PI * p);
  if (std::abs(sum) < 1e-12) return 0.0;
  return wrap01(std::arg(sum) / (2 * M_PI));
}

}  // namespace

std::optional<double> friction_use(const sim::FootState& foot, double loaded_n) {
  if (!foot.contact || !(foot.force.z() >= loaded_n)) return std::nullopt;
  const double ratio = foot.force.head<2>().norm() / foot.force.z();
  return std::isfinite(ratio) ? std::min(ratio, kMaxFrictionUse) : kMaxFrictionUse;
}

double loaded_foot_force_n(const model::RobotModel& model) { return kLoadedFootShare * model.total_mass() * 9.81; }

MetricsRecorder::MetricsRecorder(const Simulation& sim, double warmup_cycles)
    : MetricsRecorder(sim.model(), sim.setup(), warmup_cycles) {}

MetricsRecorder::MetricsRecorder(const model::RobotModel& model, const Setup& setup, double warmup_cycles)
    : model_(&model),
      contact_force_n_(setup.simulation.sensor.contact_force_n),
      dt_(setup.simulation.time_step_s),
      warmup_s_(warmup_cycles * setup.gait.cycle_fore_s),
      cycle_s_(setup.gait.cycle_fore_s),
      steady_from_s_(setup.command.ramp_end_s(setup.gait.cycle_fore_s) + setup.gait.cycle_fore_s),
      loaded_foot_n_(loaded_foot_force_n(model)) {
  m_.body_height_m = {1e9, -1e9};
  m_.pitch_rad = {1e9, -1e9};
  m_.roll_rad = {1e9, -1e9};
  m_.range_used_rad = 1e9;
  const auto& g = setup.gait;
  const double lags[4] = {0.0, g.lag_fore, g.lag_pair, g.lag_pair + g.lag_hind * g.cycle_hind_s / g.cycle_fore_s};
  for (int leg = 0; leg < 4; ++leg) {
    m_.legs[leg].planned_duty_factor = gait::is_fore(leg) ? g.duty_fore : g.duty_hind;
    m_.legs[leg].planned_touchdown_lag = wrap01(lags[leg]);
  }
  m_.planned_flight_fraction = gait::gait_figures(g).flight_fraction;
}

void MetricsRecorder::record(const Simulation& sim) {
  if (!sim.walking()) return;
  MetricsSample x;
  x.gait_time_s = sim.gait_time_s();
  x.state = &sim.state();
  x.command = sim.command();
  x.estimate = sim.ticked() ? &sim.measurement() : nullptr;
  x.plan = sim.ticked() ? &sim.controller().last().plan : nullptr;
  x.estimator_slips = sim.estimator_slips();
  x.controller_clamped = sim.actuators().state().controller_clamped;
  x.hardware_limited = sim.actuators().state().hardware_limited;
  record(x);
}

void MetricsRecorder::record(const MetricsSample& x) {
  if (x.gait_time_s < 0.0 || x.state == nullptr) return;
  const sim::RobotState& s = *x.state;
  const double t = x.gait_time_s;
  const Eigen::Matrix3d R = s.base_pose.linear();
  const Eigen::Vector3d p = s.base_pose.translation();
  const double contact_force = contact_force_n_;
  if (first_) {
    start_ = p;
    heading0_ = heading_of(R);
    for (int leg = 0; leg < 4; ++leg) in_contact_[leg] = foot_in_contact(s.feet[leg], contact_force);
    last_tau_ = s.tau;
    first_ = false;
  }
  ++samples_;
  m_.seconds = t;

  const Eigen::Vector2d travel = (p - start_).head<2>();
  m_.distance_m = travel.norm();
  m_.forward_distance_m = travel.dot(Eigen::Vector2d(std::cos(heading0_), std::sin(heading0_)));
  m_.body_height_m = {std::min(m_.body_height_m[0], p.z()), std::max(m_.body_height_m[1], p.z())};
  const double pitch = pitch_of(R), roll = roll_of(R);
  m_.pitch_rad = {std::min(m_.pitch_rad[0], pitch), std::max(m_.pitch_rad[1], pitch)};
  m_.roll_rad = {std::min(m_.roll_rad[0], roll), std::max(m_.roll_rad[1], roll)};

  const motion::Command& cmd = x.command;
  command_sum_ += cmd.forward_mps * dt_;
  if (t >= cycle_s_) {
    const Eigen::Vector3d v_heading = Eigen::AngleAxisd(-heading_of(R), Eigen::Vector3d::UnitZ()) * s.base_linear_velocity;
    tracking_sum_ += (v_heading.x() - cmd.forward_mps) * (v_heading.x() - cmd.forward_mps) * dt_;
    tracking_s_ += dt_;
    if (t >= steady_from_s_) {
      steady_speed_sum_ += v_heading.x() * dt_;
      steady_command_sum_ += cmd.forward_mps * dt_;
      steady_yaw_sum_ += s.base_angular_velocity.z() * dt_;
      steady_yaw_command_sum_ += cmd.yaw_rate_radps * dt_;
      steady_s_ += dt_;
    }
  }

  std::array<bool, 4> contact{};
  bool any_contact = false;
  for (int leg = 0; leg < 4; ++leg) {
    contact[leg] = foot_in_contact(s.feet[leg], contact_force);
    any_contact |= contact[leg];
  }
  const double com_z = s.com.z();
  const long stride = static_cast<long>(std::floor(t / cycle_s_));
  if (stride != stride_index_) {
    close_stride();
    if (t >= steady_from_s_) {
      if (steady_stride_started_) {
        steady_chord_sum_m_ += (p.head<2>() - steady_stride_start_).norm();
        ++steady_chords_;
      }
      steady_stride_start_ = p.head<2>();
      steady_stride_started_ = true;
    }
    m_.body_apex_per_stride_m.push_back(p.z());
    stride_index_ = stride;
  } else {
    m_.body_apex_per_stride_m.back() = std::max(m_.body_apex_per_stride_m.back(), p.z());
  }
  stride_com_apex_ = std::max(stride_com_apex_, com_z);
  if (any_contact) {
    stride_support_sum_ += com_z * dt_;
    stride_support_s_ += dt_;
  }

  if (x.estimate) {
    const control::Measurement& e = *x.estimate;
    estimate_v2_sum_ += (e.base_linear_velocity - s.base_linear_velocity).squaredNorm();
    ++estimate_samples_;
    m_.estimate_position_drift_m = (e.base_position - p).head<2>().norm();
    m_.estimate_height_error_m = e.base_position.z() - p.z();
    const double dh = heading_of(e.base_orientation.toRotationMatrix()) - heading_of(R);
    m_.estimate_heading_error_rad = std::remainder(dh, 2 * M_PI);
  }
  m_.estimator_slips = x.estimator_slips;

  // Joint effort and limits.
  const auto& model = *model_;
  for (int j = 0; j < model::kNumJoints; ++j) {
    const double tau = s.tau[j], dq = s.dq[j], power = tau * dq;
    EffortIntegrals& e = m_.effort;
    e.torque_squared += tau * tau * dt_;
    e.positive_work_j += std::max(0.0, power) * dt_;
    if (t >= warmup_s_) positive_work_j_ += std::max(0.0, power) * dt_;
    e.torque_rate += std::abs(tau - last_tau_[j]);
    const double over_speed = std::max(0.0, std::abs(dq) - model.figures().speed_penalty_from_radps);
    e.joint_speed_excess += over_speed * over_speed * dt_;
    const double over_power = std::max(0.0, std::abs(power) - model.figures().power_penalty_from_w);
    e.power_excess += over_power * over_power * dt_;
    if (x.controller_clamped[j]) e.clamped_time_s += dt_;
    if (x.hardware_limited[j] || s.clamped[j]) e.hardware_limited_time_s += dt_;
    const double margin = std::min(s.q[j] - model.joint(j).lower_rad, model.joint(j).upper_rad - s.q[j]);
    if (margin < 0.01) e.joint_limit_time_s += dt_;
    m_.range_used_rad = std::min(m_.range_used_rad, margin);
    m_.peak_joint_speed_radps = std::max(m_.peak_joint_speed_radps, std::abs(dq));
    m_.peak_power_w = std::max(m_.peak_power_w, std::abs(power));
    m_.peak_torque_nm = std::max(m_.peak_torque_nm, std::abs(tau));
  }
  last_tau_ = s.tau;

  // Footfalls from the measured contacts.
  const bool evaluated = t >= warmup_s_;
  bool any_touch = false;
  for (int leg = 0; leg < 4; ++leg) {
    any_touch |= s.feet[leg].contact && s.feet[leg].force.z() > 0.0;
    const bool c = contact[leg];
    LegFootfalls& f = m_.legs[leg];
    if (c && !in_contact_[leg]) {
      if (!f.liftoffs_s.empty() && t - last_liftoff_s_[leg] < kMinFlightOfFoot) {
        f.liftoffs_s.pop_back();   // a bounce: the stance goes on
      } else {
        f.touchdowns_s.push_back(t);
        if (swing_apex_[leg] > 0) m_.foot_apex_per_swing_m.push_back(swing_apex_[leg]);
      }
      swing_apex_[leg] = 0;
    }
    if (!c && in_contact_[leg]) {
      f.liftoffs_s.push_back(t);
      last_liftoff_s_[leg] = t;
    }
    if (!c) {
      const double clearance = s.feet[leg].position.z() - model.leg(leg).foot_radius_m;
      swing_apex_[leg] = std::max(swing_apex_[leg], clearance);
    }
    in_contact_[leg] = c;
    if (evaluated && c) stance_s_[leg] += dt_;
    if (const auto use = evaluated && c ? friction_use(s.feet[leg], loaded_foot_n_) : std::nullopt) {
      const double last = double(friction_histogram_.size() - 1);
      ++friction_histogram_[static_cast<std::size_t>(std::min(*use / kFrictionBin, last))];
    }
  }
  if (evaluated && x.plan) {
    for (int leg = 0; leg < 4; ++leg) {
      if (x.plan->legs[leg].state != gait::LegState::Stance) continue;
      const int pair = gait::is_fore(leg) ? 0 : 1;
      const double hip_z = (s.base_pose * model.leg(leg).hip).z();
      const double measured = hip_z - (s.feet[leg].position.z() - model.leg(leg).foot_radius_m);
      const double planned = pair == 0 ? x.plan->body.hip_height_fore_m : x.plan->body.hip_height_hind_m;
      hip_error_sum_[pair] += measured - planned;
      ++hip_error_ticks_[pair];
    }
  }
  if (evaluated) {
    if (evaluated_s_ == 0.0) start_evaluated_ = p;
    end_evaluated_ = p;
    evaluated_s_ += dt_;
    if (!any_contact) flight_s_ += dt_;
    if (!any_touch) flight_zero_s_ += dt_;
  }
}

void MetricsRecorder::close_stride() {
  // A stride counts once the footfall statistics do (after the warm-up) and when the body
  // was supported in it at all.
  if (stride_index_ >= 0 && stride_support_s_ > 0 && stride_index_ * cycle_s_ >= warmup_s_)
    m_.hop_height_per_stride_m.push_back(stride_com_apex_ - stride_support_sum_ / stride_support_s_);
  stride_com_apex_ = -1e9;
  stride_support_sum_ = stride_support_s_ = 0.0;
}

RolloutMetrics MetricsRecorder::finish(const Simulation& sim, double wall_seconds) const {
  MetricsEnd end;
  end.fell = sim.fall().fell;
  end.fall_reason = sim.fall().reason;
  end.fall_gait_time_s = end.fell ? sim.fall_time_s() - sim.setup().simulation.settle_s : -1.0;
  end.total_time_s = sim.time_s();
  return finish(end, wall_seconds);
}

RolloutMetrics MetricsRecorder::finish(const MetricsEnd& end, double wall_seconds) const {
  RolloutMetrics m = m_;
  m.fell = end.fell;
  m.fall_reason = end.fall_reason;
  m.fall_time_s = end.fell ? end.fall_gait_time_s : -1.0;
  if (samples_ == 0) {
    m.body_height_m = m.pitch_rad = m.roll_rad = {0, 0};
    m.range_used_rad = 0;
  }
  m.mean_speed_mps = m.seconds > 0 ? m.forward_distance_m / m.seconds : 0.0;
  m.command_speed_mps = m.seconds > 0 ? command_sum_ / m.seconds : 0.0;
  m.speed_tracking_error = tracking_s_ > 0 ? tracking_sum_ / tracking_s_ : 0.0;
  m.steady_speed_mps = steady_s_ > 0 ? steady_speed_sum_ / steady_s_ : 0.0;
  m.steady_command_mps = steady_s_ > 0 ? steady_command_sum_ / steady_s_ : 0.0;
  m.steady_yaw_rate_radps = steady_s_ > 0 ? steady_yaw_sum_ / steady_s_ : 0.0;
  m.steady_yaw_command_radps = steady_s_ > 0 ? steady_yaw_command_sum_ / steady_s_ : 0.0;
  // A body that turns while it moves runs a circle of radius |v| / |yaw rate|. The speed is
  // the path's, stride by stride (chord over cycle time: at 0.5 rad/s a 0.5 s stride turns
  // by 0.25 rad and its chord is 0.3 % short of the arc), not the instantaneous one: the bound
  // surges +-0.2 m/s within each stride and, turning in place at 0.5 rad/s, read as a 0.28 m
  // circle.
  if (steady_chords_ > 0 && std::abs(m.steady_yaw_rate_radps) > 1e-3)
    m.turning_radius_m = steady_chord_sum_m_ / (static_cast<double>(steady_chords_) * cycle_s_) / std::abs(m.steady_yaw_rate_radps);
  m.flight_fraction = evaluated_s_ > 0 ? flight_s_ / evaluated_s_ : 0.0;
  m.estimate_velocity_rms_mps =
      estimate_samples_ > 0 ? std::sqrt(estimate_v2_sum_ / static_cast<double>(estimate_samples_)) : 0.0;
  m.flight_fraction_zero_force = evaluated_s_ > 0 ? flight_zero_s_ / evaluated_s_ : 0.0;
  m.hop_height_m = mean_of(m.hop_height_per_stride_m);
  for (int pair = 0; pair < 2; ++pair)
    m.hip_height_error_m[pair] = hip_error_ticks_[pair] > 0 ? hip_error_sum_[pair] / static_cast<double>(hip_error_ticks_[pair]) : 0.0;
  m.foot_clearance_m = mean_of(m.foot_apex_per_swing_m);
  const double travelled = (end_evaluated_ - start_evaluated_).head<2>().norm();
  const double weight_n = model_->total_mass() * 9.81;
  m.cost_of_transport = travelled > 0.05 ? positive_work_j_ / (weight_n * travelled) : 0.0;
  const long loaded = std::accumulate(friction_histogram_.begin(), friction_histogram_.end(), 0L);
  long below = 0;
  for (std::size_t bin = 0; bin < friction_histogram_.size() && loaded > 0; ++bin) {
    below += friction_histogram_[bin];
    if (below >= kFrictionPercentile * static_cast<double>(loaded)) {
      m.required_friction = static_cast<double>(bin + 1) * kFrictionBin;   // the bin's upper edge
      break;
    }
  }
  const double total_s = end.total_time_s;
  m.real_time_factor = wall_seconds > 0 ? total_s / wall_seconds : 0.0;

  auto phases = [&](const std::vector<double>& times) {
    std::vector<double> out;
    for (double t : times)
      if (t >= warmup_s_) out.push_back(wrap01(t / cycle_s_));
    return out;
  };
  const double lf_phase = circular_mean(phases(m.legs[0].touchdowns_s));
  for (int leg = 0; leg < 4; ++leg) {
    LegFootfalls& f = m.legs[leg];
    f.duty_factor = evaluated_s_ > 0 ? stance_s_[leg] / evaluated_s_ : 0.0;
    const auto ph = phases(f.touchdowns_s);
    f.touchdown_lag = ph.empty() ? 0.0 : wrap01(circular_mean(ph) - lf_phase);
  }
  std::vector<double> lf;
  for (double t : m.legs[0].touchdowns_s)
    if (t >= warmup_s_) lf.push_back(t);
  if (lf.size() >= 2) m.mean_stride_s = (lf.back() - lf.front()) / static_cast<double>(lf.size() - 1);
  return m;
}

RolloutMetrics rejected_setup_metrics(const std::string& why) {
  RolloutMetrics m;
  m.fell = true;
  m.fall_time_s = 0.0;
  m.fall_reason = "invalid parameters: " + why;
  return m;
}

RolloutResult run_rollout(const model::RobotModel& model, const Setup& setup, const RolloutOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  Simulation sim(model, setup);
  MetricsRecorder recorder(sim);
  const double end_s = setup.simulation.settle_s + options.seconds;
  const long steps = std::lround(end_s / setup.simulation.time_step_s);
  for (long i = 0; i < steps; ++i) {
    sim.step();
    recorder.record(sim);
    if (options.on_step) options.on_step(sim);
    if (options.stop_on_fall && sim.fall().fell) break;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return {recorder.finish(sim, wall)};
}

}  // namespace pronk::rollout
