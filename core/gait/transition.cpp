#include "gait/transition.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pronk::gait {

double lag_difference(double a, double b) {
  // Half a cycle apart either way is the same distance; the tie goes backwards (the later
  // leg catches up), and "half" allows for rounding: a pair offset that a transition left
  // at 1e-12 instead of 0 must not turn the next transition round. Which way the tie goes
  // matters: the walking trot blends into the pronk and back without a fall this way and
  // falls the other way (docs/results.md).
  const double d = wrap01(b - a);
  return d >= 0.5 - 1e-9 ? d - 1.0 : d;
}

RephasePlan plan_rephase(const ApsParams& from, double pair_offset, const ApsParams& to, Rephase how) {
  // In hind cycles, the target's pair offset (its pair lag).
  const double target_offset = wrap01(to.lag_pair * to.cycle_fore_s / to.cycle_hind_s);
  RephasePlan plan;
  plan.lag_fore_change = lag_difference(from.lag_fore, to.lag_fore);
  plan.lag_hind_change = lag_difference(from.lag_hind, to.lag_hind);
  const double pair_change = lag_difference(pair_offset, target_offset);
  plan.hind_shift = -pair_change;   // KeepLf: the hind clock alone moves the pair
  if (how == Rephase::KeepLf) return plan;
  // Into a gait with flight or two-leg support the hind pair only catches up with the fore
  // pair (the long way round if need be): dropping back keeps the hind legs in stance while
  // the body runs on, and the rear sinks (leaving the bound that way put a hind knee on the
  // ground in every roll-out). Into a walk, whose three legs on the ground carry the body
  // whatever the hind pair does, it takes the shorter way (the long way round tripped it).
  const bool walk = std::min(to.duty_fore, to.duty_hind) >= kWalkDutyFactor;
  const double pair_forward = pair_change > 1e-9 ? pair_change - 1.0 : pair_change;
  // The legs' shifts: LF f, RF f - a, LH h, RH h - b, with f - h = p (the pair change),
  // each change taken one way round or the other. For given a, b, p the squares are least
  // at f = (a + 2p + b) / 4; the ways round are tried in turn.
  const RephasePlan shortest = plan;
  double best = std::numeric_limits<double>::infinity();
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const double a = shortest.lag_fore_change + i, b = shortest.lag_hind_change + j;
        const double p = walk ? pair_change + k : pair_forward + std::min(k, 0);
        if (!walk && k > 0) continue;
        const double f = (a + 2.0 * p + b) / 4.0, h = f - p;
        const double cost = f * f + (f - a) * (f - a) + h * h + (h - b) * (h - b);
        if (cost < best - 1e-12) {   // the first of equal ones: no dependence on rounding
          best = cost;
          plan = {f, h, a, b};
        }
      }
  return plan;
}

namespace {
double lerp(double a, double b, double s) { return a + s * (b - a); }
}  // namespace

ApsParams blend_aps(const ApsParams& from, const ApsParams& to, double progress, const RephasePlan& plan) {
  const double s = std::clamp(progress, 0.0, 1.0);
  if (s >= 1.0) return to;
  ApsParams a;
  a.cycle_fore_s = lerp(from.cycle_fore_s, to.cycle_fore_s, s);
  a.cycle_hind_s = lerp(from.cycle_hind_s, to.cycle_hind_s, s);
  a.duty_fore = lerp(from.duty_fore, to.duty_fore, s);
  a.duty_hind = lerp(from.duty_hind, to.duty_hind, s);
  a.lag_fore = wrap01(from.lag_fore + s * plan.lag_fore_change);
  a.lag_hind = wrap01(from.lag_hind + s * plan.lag_hind_change);
  a.lag_pair = from.lag_pair;   // the clock sets the pair lag it actually has
  return a;
}

}  // namespace pronk::gait
