#include "gui/gait_drag.h"

#include <algorithm>
#include <cmath>

#include "gait/legs.h"

namespace pronk::gui {

namespace {

// Lags in [0, 1) without the 1e-16 residue that repeated drags would leave behind.
double clean_lag(double x) { return gait::wrap01(std::round(x * 1e9) / 1e9); }

double& duty_of(gait::ApsParams& a, int leg) { return gait::is_fore(leg) ? a.duty_fore : a.duty_hind; }

// Moves leg `leg`'s touch-down by exactly `du` of its row's cycle, the other legs staying.
void shift_touchdown(gait::ApsParams& a, int leg, double du) {
  switch (leg) {
    case gait::LF:
      // LF is where the fore clock starts: it moving right is everyone else moving left.
      a.lag_fore = clean_lag(a.lag_fore - du);
      a.lag_pair = clean_lag(a.lag_pair - du);
      break;
    case gait::RF:
      a.lag_fore = clean_lag(a.lag_fore + du);
      break;
    case gait::LH:
      // du hind cycles is du * D_h / D_f fore cycles of pair lag; RH counts from LH.
      a.lag_pair = clean_lag(a.lag_pair + du * a.cycle_hind_s / a.cycle_fore_s);
      a.lag_hind = clean_lag(a.lag_hind - du);
      break;
    default:
      a.lag_hind = clean_lag(a.lag_hind + du);
      break;
  }
}

// The shift that puts the leg's touch-down on the 1 % grid of its row (LF, always at 0 of
// its row, snaps the shift itself).
double snapped_shift(const gait::ApsParams& a, int leg, double du, bool snap) {
  if (!snap) return du;
  if (leg == gait::LF) return snap_to(du, kSnapPerCycle);
  const double from = touchdown_position(a, leg);
  return snap_to(from + du, kSnapPerCycle) - from;
}

double scaled_cycle(double cycle_s, double du, bool snap) {
  double c = cycle_s * (1.0 + du);
  if (snap) c = snap_to(c, kCycleSnapPerSecond);
  return std::clamp(c, kMinCycle_s, kMaxCycle_s);
}

}  // namespace

double snap_to(double x, double per_unit) { return std::round(x * per_unit) / per_unit; }

double touchdown_position(const gait::ApsParams& a, int leg) {
  const double lh = a.lag_pair * a.cycle_fore_s / a.cycle_hind_s;
  switch (leg) {
    case gait::LF: return 0.0;
    case gait::RF: return gait::wrap01(a.lag_fore);
    case gait::LH: return gait::wrap01(lh);
    default: return gait::wrap01(lh + a.lag_hind);
  }
}

gait::ApsParams drag_gait(const gait::ApsParams& start, const DragTarget& target, double du, bool snap,
                          bool lock_cycles, double* touchdown_shift) {
  gait::ApsParams a = start;
  double moved = 0.0;
  switch (target.part) {
    case DragPart::Body:
      moved = snapped_shift(start, target.leg, du, snap);
      shift_touchdown(a, target.leg, moved);
      break;
    case DragPart::End: {
      double duty = duty_of(a, target.leg) + du;
      if (snap) duty = snap_to(duty, kSnapPerCycle);
      duty_of(a, target.leg) = std::clamp(duty, kMinDuty, 1.0);
      break;
    }
    case DragPart::Start: {
      // The lift-off stays: the touch-down moves, and the duty factor takes up the rest.
      const double duty0 = duty_of(a, target.leg);
      const double shift = std::clamp(snapped_shift(start, target.leg, du, snap), duty0 - 1.0, duty0 - kMinDuty);
      shift_touchdown(a, target.leg, shift);
      moved = shift;
      duty_of(a, target.leg) = std::clamp(std::round((duty0 - shift) * 1e9) / 1e9, kMinDuty, 1.0);
      break;
    }
    case DragPart::CycleFore:
      a.cycle_fore_s = scaled_cycle(start.cycle_fore_s, du, snap);
      if (lock_cycles) a.cycle_hind_s = a.cycle_fore_s;
      break;
    case DragPart::CycleHind:
      a.cycle_hind_s = scaled_cycle(start.cycle_hind_s, du, snap);
      if (lock_cycles) a.cycle_fore_s = a.cycle_hind_s;
      break;
  }
  if (touchdown_shift) *touchdown_shift = moved;
  return a;
}

std::optional<DragPart> hit_bar(const gait::ApsParams& aps, int leg, double u, double edge) {
  const double duty = gait::is_fore(leg) ? aps.duty_fore : aps.duty_hind;
  const double d = gait::wrap01(u - touchdown_position(aps, leg));  // from the touch-down, rightwards
  if (duty >= 1.0) {
    // Standing: the bar fills the row and its two ends meet at the touch-down.
    if (d < edge) return DragPart::Start;
    if (d > 1.0 - edge) return DragPart::End;
    return DragPart::Body;
  }
  // Short bars keep a middle third to grab the body by.
  const double e = std::min(edge, duty / 3.0);
  if (d < e || d > 1.0 - e) return DragPart::Start;
  if (std::abs(d - duty) < e) return DragPart::End;
  if (d < duty) return DragPart::Body;
  return std::nullopt;
}

}  // namespace pronk::gui
