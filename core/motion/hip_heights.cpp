#include "motion/hip_heights.h"

#include <cmath>

namespace pronk::motion {

HipHeights::HipHeights(const MotionParams& p)
    : offset_fore_(p.hip_height_fore_m),
      offset_hind_(p.hip_height_hind_m),
      fore_(p.hip_height_fore_knots),
      hind_(p.hip_height_hind_knots) {}

BodyHeightPitch HipHeights::at(double fore_phase, double hind_phase, double fore_rate, double hind_rate,
                               double spacing) const {
  BodyHeightPitch b;
  b.hip_height_fore_m = offset_fore_ + fore_.value(fore_phase);
  b.hip_height_hind_m = offset_hind_ + hind_.value(hind_phase);
  const double rate_fore = fore_.derivative(fore_phase) * fore_rate;
  const double rate_hind = hind_.derivative(hind_phase) * hind_rate;
  b.height_m = 0.5 * (b.hip_height_fore_m + b.hip_height_hind_m);
  b.height_rate_mps = 0.5 * (rate_fore + rate_hind);
  const double dh = b.hip_height_hind_m - b.hip_height_fore_m;
  b.pitch_rad = std::atan2(dh, spacing);
  // d/dt atan2(dh, L) = L dh' / (L^2 + dh^2).
  b.pitch_rate_radps = spacing * (rate_hind - rate_fore) / (spacing * spacing + dh * dh);
  return b;
}

}  // namespace pronk::motion
