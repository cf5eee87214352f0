#pragma once
// The few numbers of the robot the motion generator needs: where the hips are, the centre
// and radius of each leg's reach, and the foot radius. From a RobotModel, so a different
// URDF changes them consistently.
#include <Eigen/Core>
#include <array>

#include "gait/legs.h"

namespace pronk::model {
class RobotModel;
}

namespace pronk::motion {

struct LegGeometry {
  std::array<Eigen::Vector3d, gait::kNumLegs> hip;           // HAA joint in the base frame [m]
  std::array<Eigen::Vector3d, gait::kNumLegs> reach_centre;  // HFE joint at zero HAA, base frame [m]
  std::array<double, gait::kNumLegs> max_reach_m{};          // HFE to foot centre, leg stretched
  // HFE beside the HAA (A1: the thigh outboard of the hip motor) [m]: a foot straight
  // below the thigh stands this far out from the hip; 0 for StarlETH.
  std::array<double, gait::kNumLegs> lateral_offset_m{};
  double foot_radius_m = 0.0;

  // Fore-aft distance between the fore and the hind hips (0.505 m for StarlETH): the lever
  // of the body pitch, pitch = atan2(h_hind - h_fore, spacing).
  double hip_spacing_m() const;
  // Mean height of the hips in the base frame (0 for StarlETH: hips at the base origin).
  double mean_hip_z_m() const;

  static LegGeometry from_model(const model::RobotModel& model);
};

}  // namespace pronk::motion
