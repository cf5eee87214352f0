#pragma once
// The swing foot's path from its lift-off position to the placement target (starleth.md):
// the fore-aft coordinate blends to the target by swing_fore_aft_end of the swing, the
// lateral one between swing_lateral_start and swing_lateral_end (so a foot does not cross
// under the body early), and the height follows the swing RBF curve above the line from
// lift-off to target. The blends are smoothsteps, so the foot leaves and arrives without a
// jump in velocity relative to the target. The target may move (it follows the hip); once
// blended in, the foot moves with it.
#include <Eigen/Core>

#include "motion/motion_params.h"
#include "motion/rbf.h"

namespace pronk::motion {

struct SwingInput {
  Eigen::Vector3d liftoff;           // world [m]
  Eigen::Vector3d target;            // world [m]
  Eigen::Vector3d target_velocity = Eigen::Vector3d::Zero();  // world [m/s]
  double heading_rad = 0.0;          // yaw of the fore-aft / lateral split
  double phase = 0.0;                // swing phase s in [0, 1]
  double phase_rate = 0.0;           // ds / dt [1/s]
};

struct FootPoint {
  Eigen::Vector3d position;
  Eigen::Vector3d velocity;
};

// 0 before `start`, 1 after `end`, a C1 smoothstep in between.
double blend(double s, double start, double end);
double blend_derivative(double s, double start, double end);

FootPoint swing_foot(const SwingInput& in, const MotionParams& p, const SwingHeightCurve& height);

}  // namespace pronk::motion
