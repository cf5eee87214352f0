#pragma once
// Which of the real robot's limits a roll-out exceeded. The actuator model (actuate/)
// enforces the controller clamp (20 Nm), the drives' 30 Nm and their speed limit; a gait
// that needed them cut its commands, and that is reported here with the time it did. The
// power limit and the joint range are reported, not enforced, so that a gait which only
// works beyond them (the paper's gallop and pace) still runs in simulation and says so.
#include <string>
#include <vector>

#include "actuate/actuator.h"
#include "model/robot_model.h"
#include "rollout/metrics.h"

namespace pronk::rollout {

// How far the drive's first-order torque lag may carry the applied torque past the
// controller clamp before it counts as exceeding it [Nm].
inline constexpr double kTorqueLagAllowanceNm = 0.5;
// The joints' mechanical stops are stiff but not rigid in the simulation: a joint pressed
// into its stop passes it by a few milliradians. Beyond this it counts as exceeding it.
inline constexpr double kJointRangeAllowanceRad = 0.01;

// One phrase per exceeded limit, e.g. "the joint speed limit (10 rad/s): 12.3 rad/s".
std::vector<std::string> exceeded_limits(const model::RobotModel& model, const RolloutMetrics& m);

// One line on how much the controller clamp and the drives' limits cut the commands
// (they hold by construction, so this is information, not an exceeded limit).
std::string clamp_report(const model::RobotModel& model, const RolloutMetrics& m);

}  // namespace pronk::rollout
