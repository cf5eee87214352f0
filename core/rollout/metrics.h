#pragma once
// What a roll-out measured, accumulated online at every physics step so that a long
// roll-out needs no trace in memory: distance and speed, body height and pitch ranges,
// the footfalls of each leg from its contacts (duty factor, touch-down lag), flight,
// peak joint speed and power, and the integrals the optimizer's cost terms (eq. 3) use.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rollout/simulation.h"

namespace pronk::rollout {

struct LegFootfalls {
  std::vector<double> touchdowns_s;   // gait time of each measured touch-down
  std::vector<double> liftoffs_s;
  double duty_factor = 0.0;           // measured stance fraction over the evaluated cycles
  double touchdown_lag = 0.0;         // mean touch-down phase after LF's, fraction of D_f, [0, 1)
  double planned_duty_factor = 0.0;
  double planned_touchdown_lag = 0.0;
};

// Integrals and extremes for the cost terms, over the walking part of the roll-out.
struct EffortIntegrals {
  double torque_squared = 0.0;          // sum_i int tau_i^2 dt [N^2 m^2 s]
  double positive_work_j = 0.0;         // sum_i int max(0, tau_i dq_i) dt
  double torque_rate = 0.0;             // sum_i int |d tau_i / dt| dt [Nm]
  double joint_speed_excess = 0.0;      // sum_i int max(0, |dq_i| - 8)^2 dt
  double power_excess = 0.0;            // sum_i int max(0, |tau_i dq_i| - 150)^2 dt
  double clamped_time_s = 0.0;          // sum_i time with joint i's command cut by the controller clamp (20 Nm)
  double hardware_limited_time_s = 0.0; // sum_i time with joint i cut by the drive (30 Nm, 10 rad/s)
  double joint_limit_time_s = 0.0;      // sum_i time with joint i within 0.01 rad of a limit
};

struct RolloutMetrics {
  bool fell = false;
  double fall_time_s = -1.0;            // gait time of the fall
  std::string fall_reason;
  double seconds = 0.0;                 // gait time simulated
  double distance_m = 0.0;              // base travel in the ground plane
  double forward_distance_m = 0.0;      // along the initial heading
  double mean_speed_mps = 0.0;          // forward distance / seconds
  double command_speed_mps = 0.0;       // mean commanded forward speed
  double speed_tracking_error = 0.0;    // int (v_fwd - v_cmd)^2 dt / seconds, after the first stride
  // Mean forward speed and command once the command ramp is over (plus one stride).
  double steady_speed_mps = 0.0;
  double steady_command_mps = 0.0;
  // The same for turning: the base's mean yaw rate (world z) and the commanded one.
  double steady_yaw_rate_radps = 0.0;
  double steady_yaw_command_radps = 0.0;
  double turning_radius_m = 0.0;        // of the steady part's path; 0 when it does not turn
  std::array<double, 2> body_height_m{};   // [min, max] of the base origin
  std::array<double, 2> pitch_rad{};
  std::array<double, 2> roll_rad{};
  double flight_fraction = 0.0;         // share of the evaluated time with no foot in contact (< 10 N)
  double flight_fraction_zero_force = 0.0;  // share with no contact force at all on any foot
  double planned_flight_fraction = 0.0; // what the APS diagram plans
  // The rise of the whole-body centre of mass above its mean height while in support,
  // per stride, averaged over the evaluated strides [m].
  double hop_height_m = 0.0;
  std::vector<double> hop_height_per_stride_m;
  double foot_clearance_m = 0.0;        // mean of foot_apex_per_swing_m
  // The state estimator against the truth (walking part, at the control ticks): RMS of
  // the base velocity error, and at the end the horizontal position drift, the height
  // error and the heading error.
  double estimate_velocity_rms_mps = 0.0;
  double estimate_position_drift_m = 0.0;
  double estimate_height_error_m = 0.0;
  double estimate_heading_error_rad = 0.0;
  int estimator_slips = 0;   // feet the slip gate re-anchored (estimate/state_estimator.h)
  // Positive mechanical work of all joints / (m g distance travelled): dimensionless.
  double cost_of_transport = 0.0;
  // The friction coefficient the gait needs (biomechanics' "required coefficient of
  // friction"): the 95th percentile of |F_t| / F_n over the evaluated samples of every
  // loaded foot (F_n at least loaded_foot_force_n, below). Ground with less
  // friction than this, a wet plank, makes the feet slide.
  double required_friction = 0.0;
  // How well the body holds its planned hip heights (issue 10): per pair (fore, hind) the
  // mean of measured minus planned hip height over the control ticks of each of its legs
  // in planned stance (in flight nothing holds a height). Measured: the leg's HAA joint
  // over its foot's ground (the foot centre less its radius) [m].
  std::array<double, 2> hip_height_error_m{};
  std::array<LegFootfalls, 4> legs;
  double peak_joint_speed_radps = 0.0;
  double peak_power_w = 0.0;
  double peak_torque_nm = 0.0;
  double range_used_rad = 0.0;          // closest approach to a joint limit (negative: beyond)
  EffortIntegrals effort;
  std::vector<double> body_apex_per_stride_m;   // highest base height in each fore cycle
  std::vector<double> foot_apex_per_swing_m;    // highest foot clearance in each swing (all legs)
  double mean_stride_s = 0.0;           // measured mean LF touch-down interval
  double real_time_factor = 0.0;
};

// The friction a foot uses, |F_t| / F_n, up to 2 (no ground offers more; a non-finite
// force counts as that), for `pronk eval`'s required friction and the GUI's plot. None
// for a foot off the ground or carrying less than `loaded_n`: at touch-down and lift-off
// a small tangential force gives ratios that no ground has to supply.
std::optional<double> friction_use(const sim::FootState& foot, double loaded_n);
// The load from which a foot counts: 10 % of the robot's weight [N].
double loaded_foot_force_n(const model::RobotModel& model);

// One physics step as the recorder sees it: what a Simulation gives at every step, or a
// synthetic sequence in a test.
struct MetricsSample {
  double gait_time_s = 0.0;                    // negative while settling (not recorded)
  const sim::RobotState* state = nullptr;      // the truth
  motion::Command command;
  const control::Measurement* estimate = nullptr;   // the controller's input at a control tick; else null
  const motion::MotionPlan* plan = nullptr;         // the controller's plan at a control tick; else null
  int estimator_slips = 0;                          // feet the estimator's slip gate re-anchored so far
  std::array<bool, model::kNumJoints> controller_clamped{};   // the actuators' flags of this step
  std::array<bool, model::kNumJoints> hardware_limited{};
};

// How a roll-out ended, for MetricsRecorder::finish.
struct MetricsEnd {
  bool fell = false;
  std::string fall_reason;
  double fall_gait_time_s = -1.0;
  double total_time_s = 0.0;                   // simulated, settling included
};

// Accumulates RolloutMetrics from a Simulation (or MetricsSamples), one physics step at a time.
class MetricsRecorder {
 public:
  // The first `warmup_cycles` fore cycles of the gait are left out of footfall statistics.
  // `model` must outlive the recorder.
  MetricsRecorder(const model::RobotModel& model, const Setup& setup, double warmup_cycles = 2.0);
  explicit MetricsRecorder(const Simulation& sim, double warmup_cycles = 2.0);
  void record(const Simulation& sim);
  void record(const MetricsSample& sample);
  RolloutMetrics finish(const Simulation& sim, double wall_seconds) const;
  RolloutMetrics finish(const MetricsEnd& end, double wall_seconds) const;

 private:
  void close_stride();
  const model::RobotModel* model_;
  double contact_force_n_;
  double estimate_v2_sum_ = 0.0;
  long estimate_samples_ = 0;
  RolloutMetrics m_;
  Eigen::Vector3d start_evaluated_ = Eigen::Vector3d::Zero(), end_evaluated_ = Eigen::Vector3d::Zero();
  double dt_;
  double warmup_s_;
  double cycle_s_;
  Eigen::Vector3d start_;
  double heading0_ = 0.0;
  double evaluated_s_ = 0.0, flight_s_ = 0.0, flight_zero_s_ = 0.0, positive_work_j_ = 0.0, command_sum_ = 0.0, tracking_sum_ = 0.0, tracking_s_ = 0.0;
  double steady_from_s_ = 0.0;
  double loaded_foot_n_ = 0.0;
  double steady_s_ = 0.0, steady_speed_sum_ = 0.0, steady_command_sum_ = 0.0;
  double steady_yaw_sum_ = 0.0, steady_yaw_command_sum_ = 0.0;
  // The path of the steady part, stride by stride: the base's position at the last stride
  // boundary, and the chords between boundaries (for the turning radius).
  Eigen::Vector2d steady_stride_start_ = Eigen::Vector2d::Zero();
  bool steady_stride_started_ = false;
  double steady_chord_sum_m_ = 0.0;
  long steady_chords_ = 0;
  std::array<double, 4> last_liftoff_s_{};
  std::array<double, 4> stance_s_{};
  std::array<bool, 4> in_contact_{};
  std::array<double, 4> swing_apex_{};
  // |F_t| / F_n of loaded feet in bins of kFrictionBin (the last bin holds everything above).
  std::array<long, 400> friction_histogram_{};
  std::array<double, 2> hip_error_sum_{};
  std::array<long, 2> hip_error_ticks_{};
  model::JointVector last_tau_ = model::JointVector::Zero();
  // This stride's centre of mass: highest, and sum and time while in support.
  double stride_com_apex_ = -1e9, stride_support_sum_ = 0.0, stride_support_s_ = 0.0;
  bool first_ = true;
  long stride_index_ = -1;
  int samples_ = 0;
};

struct RolloutOptions {
  double seconds = 20.0;              // of gait, after the settle phase
  bool stop_on_fall = true;
  // Called after every physics step (telemetry, the trace CSV); may be empty.
  std::function<void(const Simulation&)> on_step;
};

struct RolloutResult {
  RolloutMetrics metrics;
};

// What a roll-out of a setup the controller rejects reports: a fall at t = 0 with the
// reason, so an optimizer ranks it last and a suite counts it failed.
RolloutMetrics rejected_setup_metrics(const std::string& why);

// One closed-loop roll-out: settle, then `seconds` of the setup's gait.
RolloutResult run_rollout(const model::RobotModel& model, const Setup& setup, const RolloutOptions& options = {});

}  // namespace pronk::rollout
