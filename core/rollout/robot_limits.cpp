#include "rollout/robot_limits.h"

#include <cstdio>

namespace pronk::rollout {

std::vector<std::string> exceeded_limits(const model::RobotModel& model, const RolloutMetrics& m) {
  std::vector<std::string> out;
  char buf[160];
  const double speed_limit = model.velocity_limits().minCoeff();
  if (m.peak_joint_speed_radps > speed_limit) {
    std::snprintf(buf, sizeof buf, "the joint speed limit (%g rad/s): peak %.1f rad/s", speed_limit,
                  m.peak_joint_speed_radps);
    out.push_back(buf);
  }
  const double power_limit = model.figures().power_limit_w;
  if (m.peak_power_w > power_limit) {
    std::snprintf(buf, sizeof buf, "the actuator power (%g W): peak %.0f W", power_limit, m.peak_power_w);
    out.push_back(buf);
  }
  // The actuator model clamps every command at the controller clamp (20 Nm), so the applied torque cannot pass
  // it; the drive's torque lag may carry it a little further. More would be a bug.
  const double clamp = actuate::ActuatorLimits::of(model).controller_clamp_nm;
  if (m.peak_torque_nm > clamp + kTorqueLagAllowanceNm) {
    std::snprintf(buf, sizeof buf, "the controller clamp (%g Nm): peak torque %.1f Nm", clamp, m.peak_torque_nm);
    out.push_back(buf);
  }
  if (m.range_used_rad < -kJointRangeAllowanceRad) {
    std::snprintf(buf, sizeof buf, "the joint range: %.3f rad from a limit at the closest", m.range_used_rad);
    out.push_back(buf);
  }
  return out;
}

}  // namespace pronk::rollout

namespace pronk::rollout {

std::string clamp_report(const model::RobotModel& model, const RolloutMetrics& m) {
  char buf[200];
  const double joint_s = m.seconds * model::kNumJoints;
  std::snprintf(buf, sizeof buf,
                "controller clamp (%g Nm) cut commands for %.3f joint-seconds (%.2f %% of joint time); "
                "the drives' torque and speed limits for %.3f",
                model.figures().controller_clamp_nm, m.effort.clamped_time_s, joint_s > 0 ? 100 * m.effort.clamped_time_s / joint_s : 0.0,
                m.effort.hardware_limited_time_s);
  return buf;
}

}  // namespace pronk::rollout
