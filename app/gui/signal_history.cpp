#include "gui/signal_history.h"

#include <cmath>

namespace pronk::gui {

void SignalHistory::offer(const sim::RobotState& s) {
  if (!samples_.empty()) {
    const double last = samples_.back().time_s;
    if (s.time_s < last) samples_.clear();  // a reset
    else if (s.time_s < last + period_s_ - 1e-9) return;
  }
  SignalSample x;
  x.time_s = float(s.time_s);
  for (int j = 0; j < model::kNumJoints; ++j) {
    x.tau_desired[j] = float(s.tau_commanded[j]);
    x.tau_applied[j] = float(s.tau[j]);
    x.speed[j] = float(s.dq[j]);
    x.power[j] = float(s.tau[j] * s.dq[j]);
  }
  x.body_height_m = float(s.base_pose.translation().z());
  // Pitch about the body's y axis, positive nose down (right-handed, z up, x forward).
  const Eigen::Vector3d ax = s.base_pose.linear().col(0);
  x.pitch_rad = float(std::atan2(-ax.z(), std::hypot(ax.x(), ax.y())));
  for (int leg = 0; leg < model::kNumLegs; ++leg) x.contact[leg] = s.feet[leg].contact;
  samples_.push_back(x);
  while (!samples_.empty() && samples_.front().time_s < x.time_s - window_s_) samples_.pop_front();
}

}  // namespace pronk::gui
