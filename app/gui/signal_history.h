#pragma once
// SignalHistory: the last seconds of the live simulation for the plots panel (the paper's
// Fig. 5): per joint the desired (commanded, before clamping) and applied torque, the
// speed and the mechanical power tau * dq; the body height and pitch; the feet's
// measured contacts and the friction each loaded foot uses (|F_t| / F_n, the signal
// behind `pronk eval`'s required friction). Sampled at a fixed period of simulated time so the plots look the
// same at every simulation speed.
#include <array>
#include <deque>
#include <string>

#include "model/robot_model.h"
#include "sim/world.h"

namespace pronk::gui {

struct SignalSample {
  float time_s = 0;
  std::array<float, model::kNumJoints> tau_desired{}, tau_applied{}, speed{}, power{};
  float body_height_m = 0;
  float pitch_rad = 0;
  std::array<bool, model::kNumLegs> contact{};
  // rollout::friction_use of a foot carrying at least the loaded-foot force; 0 otherwise.
  std::array<float, model::kNumLegs> friction_use{};
};

class SignalHistory {
 public:
  // A foot's friction use is shown from `loaded_foot_n` of normal force (below it, at
  // touch-down and lift-off, the ratio says nothing about the ground).
  explicit SignalHistory(double window_s = 4.0, double period_s = 0.004, double loaded_foot_n = 20.0)
      : window_s_(window_s), period_s_(period_s), loaded_foot_n_(loaded_foot_n) {}

  // Offers the state after a physics step; it is kept if a period has passed since the
  // last sample (a state from before the last sample starts the history over).
  void offer(const sim::RobotState& state);
  void clear() { samples_.clear(); }

  const std::deque<SignalSample>& samples() const { return samples_; }
  // The window as CSV, one row per sample, with the column names of the telemetry CSV
  // (docs/telemetry.md) where the signal is the same: time_s, LF_HAA_tau_desired_nm, ...
  std::string csv() const;
  double window_s() const { return window_s_; }

 private:
  double window_s_, period_s_, loaded_foot_n_;
  std::deque<SignalSample> samples_;
};

}  // namespace pronk::gui
