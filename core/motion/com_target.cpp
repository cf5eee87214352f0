#include "motion/com_target.h"

namespace pronk::motion {

double com_weight(gait::LegState state, double phase, const MotionParams& p) {
  const double w0 = p.com_weight_min;
  if (state == gait::LegState::Stance) {
    if (phase <= p.com_stance_phase0) return 1.0;
    return 1.0 - (1.0 - w0) * (phase - p.com_stance_phase0) / (1.0 - p.com_stance_phase0);
  }
  if (phase <= p.com_swing_phase0) return w0;
  return w0 + (1.0 - w0) * (phase - p.com_swing_phase0) / (1.0 - p.com_swing_phase0);
}

Eigen::Vector2d com_target(const std::array<Eigen::Vector3d, gait::kNumLegs>& feet,
                           const std::array<double, gait::kNumLegs>& weights) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double total = 0.0;
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    sum += weights[leg] * feet[leg].head<2>();
    total += weights[leg];
  }
  return sum / total;
}

}  // namespace pronk::motion
