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
  if (m.peak_power_w > kActuatorPowerLimitW) {
    std::snprintf(buf, sizeof buf, "the actuator power (%g W): peak %.0f W", kActuatorPowerLimitW, m.peak_power_w);
    out.push_back(buf);
  }
  if (m.effort.clamped_time_s > 0) {
    std::snprintf(buf, sizeof buf, "the torque limit (%g Nm): clamped for %.3f joint-seconds",
                  model.effort_limits().minCoeff(), m.effort.clamped_time_s);
    out.push_back(buf);
  }
  if (m.range_used_rad < 0.01) {
    std::snprintf(buf, sizeof buf, "the joint range: %.3f rad from a limit at the closest", m.range_used_rad);
    out.push_back(buf);
  }
  return out;
}

}  // namespace pronk::rollout
