#include "gait/transition.h"

#include <algorithm>
#include <cmath>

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

namespace {
double lerp(double a, double b, double s) { return a + s * (b - a); }
double lerp_lag(double a, double b, double s) { return wrap01(a + s * lag_difference(a, b)); }
}  // namespace

ApsParams blend_aps(const ApsParams& from, const ApsParams& to, double progress) {
  const double s = std::clamp(progress, 0.0, 1.0);
  if (s >= 1.0) return to;
  ApsParams a;
  a.cycle_fore_s = lerp(from.cycle_fore_s, to.cycle_fore_s, s);
  a.cycle_hind_s = lerp(from.cycle_hind_s, to.cycle_hind_s, s);
  a.duty_fore = lerp(from.duty_fore, to.duty_fore, s);
  a.duty_hind = lerp(from.duty_hind, to.duty_hind, s);
  a.lag_fore = lerp_lag(from.lag_fore, to.lag_fore, s);
  a.lag_hind = lerp_lag(from.lag_hind, to.lag_hind, s);
  a.lag_pair = from.lag_pair;   // the clock sets the pair lag it actually has
  return a;
}

}  // namespace pronk::gait
