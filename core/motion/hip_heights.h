#pragma once
// Body height and pitch from the fore and hind hip height curves (starleth.md): each pair's
// hip height is an offset plus a periodic RBF curve over that pair's clock phase; the body
// height is their mean and the pitch atan2(h_hind - h_fore, hip spacing), so a hind hip
// above the fore hip pitches the nose down (positive about the y axis, which points left).
#include "motion/motion_params.h"
#include "motion/rbf.h"

namespace pronk::motion {

struct BodyHeightPitch {
  double hip_height_fore_m = 0.0, hip_height_hind_m = 0.0;
  double height_m = 0.0;        // hips over the ground, mean of fore and hind
  double height_rate_mps = 0.0;
  double pitch_rad = 0.0;
  double pitch_rate_radps = 0.0;
};

class HipHeights {
 public:
  HipHeights() = default;
  explicit HipHeights(const MotionParams& p);

  // Phases of the fore and hind clocks and their rates (1 / D) [1/s].
  BodyHeightPitch at(double fore_phase, double hind_phase, double fore_rate, double hind_rate,
                     double hip_spacing_m) const;

  const PeriodicRbfCurve& fore() const { return fore_; }
  const PeriodicRbfCurve& hind() const { return hind_; }

 private:
  double offset_fore_ = 0.0, offset_hind_ = 0.0;
  PeriodicRbfCurve fore_, hind_;
};

}  // namespace pronk::motion
