#pragma once
// Which of the real robot's limits a roll-out exceeded. The simulation only clamps torque
// at the actuator's 30 Nm; speed and power limits are reported, not enforced, so that a
// gait which only works beyond them (the paper's gallop and pace) still runs in simulation
// and says so.
#include <string>
#include <vector>

#include "model/robot_model.h"
#include "rollout/metrics.h"

namespace pronk::rollout {

inline constexpr double kActuatorPowerLimitW = 180.0;   // starleth.md

// One phrase per exceeded limit, e.g. "the joint speed limit (10 rad/s): 12.3 rad/s".
std::vector<std::string> exceeded_limits(const model::RobotModel& model, const RolloutMetrics& m);

}  // namespace pronk::rollout
