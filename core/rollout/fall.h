#pragma once
// When a roll-out counts as a fall (issue 4): the base below the robot's fall height
// (RobotFigures::fall_height_m, StarlETH's 0.2 m), the trunk or a knee touching the
// ground, roll or pitch over 60 degrees; and when the simulation diverged.
#include <string>

#include "sim/world.h"

namespace pronk::rollout {

struct FallCheck {
  bool fell = false;
  std::string reason;   // empty when standing
};

FallCheck check_fall(const sim::RobotState& state, double fall_height_m);

}  // namespace pronk::rollout
