#include "gui/signal_history.h"

#include <cmath>
#include <cstdio>

#include "rollout/metrics.h"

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
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    x.contact[leg] = s.feet[leg].contact;
    x.friction_use[leg] = float(rollout::friction_use(s.feet[leg], loaded_foot_n_).value_or(0.0));
  }
  samples_.push_back(x);
  while (!samples_.empty() && samples_.front().time_s < x.time_s - window_s_) samples_.pop_front();
}

std::string SignalHistory::csv() const {
  static constexpr const char* kJoints[] = {"HAA", "HFE", "KFE"};
  static constexpr const char* kLegs[] = {"LF", "RF", "LH", "RH"};
  std::string out = "time_s";
  for (const char* leg : kLegs)
    for (const char* j : kJoints)
      for (const char* col : {"_tau_desired_nm", "_tau_applied_nm", "_dq_radps", "_power_w"})
        out += std::string(",") + leg + "_" + j + col;
  out += ",true_base_pos_z_m,true_pitch_rad";
  for (const char* leg : kLegs) out += std::string(",") + leg + "_contact";
  for (const char* leg : kLegs) out += std::string(",") + leg + "_friction_use";
  out += "\n";
  char buf[32];
  auto add = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.6g", v);
    out += buf;
  };
  for (const SignalSample& x : samples_) {
    std::snprintf(buf, sizeof buf, "%.6g", x.time_s);
    out += buf;
    for (int j = 0; j < model::kNumJoints; ++j) {
      add(x.tau_desired[j]);
      add(x.tau_applied[j]);
      add(x.speed[j]);
      add(x.power[j]);
    }
    add(x.body_height_m);
    add(x.pitch_rad);
    for (bool c : x.contact) add(c ? 1.0 : 0.0);
    for (float r : x.friction_use) add(r);
    out += "\n";
  }
  return out;
}

}  // namespace pronk::gui
