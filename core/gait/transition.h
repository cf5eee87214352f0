#pragma once
// Gait transitions while running (the paper's future work, Section V): the APS
// parameters move from one pattern to another over a number of fore strides instead of
// jumping. Durations and duty factors are interpolated; the fore and hind lags move along
// the shorter way round the cycle. The pair lag is not interpolated as a number: the hind
// clock runs at its own period during the blend (D_h != D_f, which the APS pattern allows)
// so that the hind pair re-phases against the fore pair continuously. GaitClock does the
// re-phasing (gait/schedule.h); this file holds the arithmetic it shares with tests.
#include "gait/aps.h"

namespace pronk::gait {

// b - a taken the shorter way round the cycle: in [-0.5, 0.5) (a tie, to within 1e-9,
// is -0.5).
double lag_difference(double a, double b);

// The pattern a fraction `progress` in [0, 1] of the way from `from` to `to` (the pair lag
// and the hind cycle excepted, which the clock steers): progress 1 gives `to` exactly.
ApsParams blend_aps(const ApsParams& from, const ApsParams& to, double progress);

}  // namespace pronk::gait
