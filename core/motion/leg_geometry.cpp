#include "motion/leg_geometry.h"

#include "model/robot_model.h"

namespace pronk::motion {

static_assert(gait::kNumLegs == model::kNumLegs, "gait and model agree on the legs");

double LegGeometry::hip_spacing_m() const {
  return 0.5 * (hip[gait::LF].x() + hip[gait::RF].x()) - 0.5 * (hip[gait::LH].x() + hip[gait::RH].x());
}

double LegGeometry::mean_hip_z_m() const {
  double z = 0.0;
  for (const auto& h : hip) z += h.z();
  return z / gait::kNumLegs;
}

LegGeometry LegGeometry::from_model(const model::RobotModel& m) {
  LegGeometry g;
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    g.hip[leg] = m.leg(leg).hip;
    g.reach_centre[leg] = m.leg_frames(leg, model::LegJoints::Zero())[1].translation();
    g.max_reach_m[leg] = m.max_reach(leg);
    g.lateral_offset_m[leg] = m.leg(leg).lateral_offset_m;
  }
  g.foot_radius_m = m.leg(0).foot_radius_m;
  return g;
}

}  // namespace pronk::motion
