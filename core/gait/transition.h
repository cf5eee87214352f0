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

// How the four legs re-phase during a transition. A pattern fixes only the legs' phases
// relative to each other, so a new one can be reached by moving them in many ways:
//   KeepLf: LF keeps its rhythm; RF, LH and RH each take the shorter way to their new lag
//           behind it (a tie of half a cycle goes backwards).
//   LeastMovement: the fore and hind clocks both drift, so that the four legs' phase
//           shifts together are as small as they can be (least squares over the ways
//           round), with one rule: unless the new gait walks, the hind pair only catches
//           up with the fore pair (plan_rephase says why). What rollout::GaitChange, the
//           CLI and the GUI use unless told otherwise.
// Over 28 changes between the shipped gaits, 8 moments each in both engines, KeepLf fell
// 28 times in 448 roll-outs and LeastMovement 9 (docs/results.md).
enum class Rephase { KeepLf, LeastMovement };
// A pattern whose legs are all in stance at least this share of their cycle walks: three
// legs or more on the ground at every moment (Rephase::LeastMovement treats it apart).
inline constexpr double kWalkDutyFactor = 0.75;

// The phase shifts (cycles) one transition makes: each clock's extra advance over the
// whole blend (fore: LF's, hind: LH's) and the change of the fore and hind lags. The pair
// offset (fore phase - hind phase) moves by fore_shift - hind_shift.
struct RephasePlan {
  double fore_shift = 0.0;
  double hind_shift = 0.0;
  double lag_fore_change = 0.0;
  double lag_hind_change = 0.0;
  bool operator==(const RephasePlan&) const = default;
};
// From the pattern `from` with the clocks' pair offset `pair_offset` now, to `to`.
RephasePlan plan_rephase(const ApsParams& from, double pair_offset, const ApsParams& to, Rephase how);

// The pattern a fraction `progress` in [0, 1] of the way from `from` to `to` along `plan`
// (the pair lag, which the clocks' drift sets, stays from's): progress 1 gives `to` exactly.
ApsParams blend_aps(const ApsParams& from, const ApsParams& to, double progress, const RephasePlan& plan);

}  // namespace pronk::gait
