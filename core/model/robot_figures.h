#pragma once
// The robot's figures a URDF has no place for: what its controller allows, when a gait
// counts as over its limits or fallen, and how hard the stress suite disturbs it. The
// defaults are StarlETH's (starleth.md, issue 10); another robot's robot.json gives its
// own (model/robot_description.h), so the controller, the metrics and the stress suite
// judge every robot by its own size.
#include <Eigen/Core>

namespace pronk::model {

struct RobotFigures {
  // The controller clamps every joint command to +-this [Nm] (StarlETH: 20 Nm, below the
  // drives' 30 Nm URDF effort).
  double controller_clamp_nm = 20.0;
  // Mechanical power per joint the drives deliver [W]; roll-outs above it are reported.
  double power_limit_w = 180.0;
  // The cost's penalties start here (the paper's Section III-A: 150 W, 80 % of 10 rad/s).
  double power_penalty_from_w = 150.0;
  double speed_penalty_from_radps = 8.0;
  // A roll-out falls when the base origin goes below this [m].
  double fall_height_m = 0.2;

  // The stress suite's disturbances (rollout/stress.h), sized for this robot.
  double push_force_n = 60.0;                // for 0.2 s, from four sides
  double step_height_m = 0.05;               // unperceived step up and down
  double payload_kg = 3.0;                   // off the centre of the trunk, at:
  Eigen::Vector3d payload_offset_m{0.10, 0.06, 0.08};

  bool operator==(const RobotFigures&) const = default;
};

}  // namespace pronk::model
