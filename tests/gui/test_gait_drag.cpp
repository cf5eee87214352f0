// The gait diagram's drag arithmetic: only the dragged leg's touch-down moves, the lags
// wrap around the cycle, values snap to 1 %, ends change the pair's duty factor, the
// cycle handles scale D_f and D_h.
#include <gtest/gtest.h>

#include <cmath>

#include "gait/legs.h"
#include "gui/gait_drag.h"

namespace pronk::gui {
namespace {

using gait::ApsParams;

// D_f, D_h, DF_f, DF_h, FL, PL, HL in the paper's order.
ApsParams aps(double df, double dh, double duty_f, double duty_h, double fl, double pl, double hl) {
  ApsParams a;
  a.cycle_fore_s = df;
  a.cycle_hind_s = dh;
  a.duty_fore = duty_f;
  a.duty_hind = duty_h;
  a.lag_fore = fl;
  a.lag_pair = pl;
  a.lag_hind = hl;
  return a;
}

double circular(double a, double b) {
  const double d = gait::wrap01(a - b);
  return std::min(d, 1.0 - d);
}

// Absolute touch-down times [s] of the four legs within one cycle of each pair, counted
// from a fixed instant: LF's touch-down plus `lf_shift_s` (LF itself moves when dragged).
std::array<double, 4> touchdowns(const ApsParams& a, double lf_shift_s = 0.0) {
  const double lh = lf_shift_s + a.lag_pair * a.cycle_fore_s;
  return {lf_shift_s, lf_shift_s + a.lag_fore * a.cycle_fore_s, lh, lh + a.lag_hind * a.cycle_hind_s};
}

void expect_same_time(double t1, double t2, double period, const char* what) {
  const double d = std::fmod(std::abs(t1 - t2), period);
  EXPECT_NEAR(std::min(d, period - d), 0.0, 1e-9) << what;
}

TEST(GaitDrag, MovingLhChangesPairLagAndHindLagSoThatRhStays) {
  const ApsParams a = aps(0.8, 0.8, 0.5, 0.5, 0.5, 0.5, 0.5);
  const ApsParams b = drag_gait(a, {gait::LH, DragPart::Body}, 0.25, true);
  EXPECT_DOUBLE_EQ(b.lag_pair, 0.75);
  EXPECT_DOUBLE_EQ(b.lag_hind, 0.25);
  EXPECT_DOUBLE_EQ(b.lag_fore, a.lag_fore);
  const auto t0 = touchdowns(a), t1 = touchdowns(b);
  expect_same_time(t1[gait::RF], t0[gait::RF], a.cycle_fore_s, "RF");
  expect_same_time(t1[gait::RH], t0[gait::RH], a.cycle_hind_s, "RH");
  expect_same_time(t1[gait::LH], t0[gait::LH] + 0.25 * a.cycle_hind_s, a.cycle_hind_s, "LH moved");
}

TEST(GaitDrag, MovingLhWithDifferentCyclesKeepsRhInHindCycles) {
  // D_h != D_f: a shift of du hind cycles is du * D_h / D_f of pair lag.
  const ApsParams a = aps(0.8, 1.0, 0.5, 0.5, 0.5, 0.4, 0.5);
  const ApsParams b = drag_gait(a, {gait::LH, DragPart::Body}, 0.1, false);
  EXPECT_NEAR(b.lag_pair, 0.4 + 0.1 * 1.0 / 0.8, 1e-9);
  EXPECT_NEAR(b.lag_hind, 0.4, 1e-9);
  const auto t0 = touchdowns(a), t1 = touchdowns(b);
  expect_same_time(t1[gait::RH], t0[gait::RH], a.cycle_hind_s, "RH");
  expect_same_time(t1[gait::LH], t0[gait::LH] + 0.1, a.cycle_hind_s, "LH moved by 0.1 s");
}

TEST(GaitDrag, MovingTheReferenceLfShiftsTheOtherLagsBack) {
  const ApsParams a = aps(0.5, 0.5, 0.4, 0.4, 0.0, 0.5, 0.0);  // bound
  const ApsParams b = drag_gait(a, {gait::LF, DragPart::Body}, 0.1, true);
  EXPECT_NEAR(b.lag_fore, 0.9, 1e-9);  // wraps: RF now 90 % after the new LF
  EXPECT_NEAR(b.lag_pair, 0.4, 1e-9);
  EXPECT_DOUBLE_EQ(b.lag_hind, a.lag_hind);
  const auto t0 = touchdowns(a), t1 = touchdowns(b, 0.1 * a.cycle_fore_s);
  for (int leg : {gait::RF, gait::LH, gait::RH}) expect_same_time(t1[leg], t0[leg], a.cycle_fore_s, gait::kLegNames[leg]);
}

TEST(GaitDrag, RfAndRhMoveTheirOwnLagOnly) {
  const ApsParams a = aps(0.8, 0.8, 0.5, 0.5, 0.5, 0.5, 0.5);
  const ApsParams rf = drag_gait(a, {gait::RF, DragPart::Body}, -0.2, true);
  EXPECT_DOUBLE_EQ(rf.lag_fore, 0.3);
  EXPECT_DOUBLE_EQ(rf.lag_pair, 0.5);
  EXPECT_DOUBLE_EQ(rf.lag_hind, 0.5);
  const ApsParams rh = drag_gait(a, {gait::RH, DragPart::Body}, 0.7, true);
  EXPECT_DOUBLE_EQ(rh.lag_hind, 0.2);  // 0.5 + 0.7 wraps to 0.2
  EXPECT_DOUBLE_EQ(rh.lag_pair, 0.5);
}

TEST(GaitDrag, WrapsAroundTheCycleEnd) {
  const ApsParams a = aps(0.8, 0.8, 0.5, 0.5, 0.5, 0.5, 0.5);
  const ApsParams b = drag_gait(a, {gait::LH, DragPart::Body}, 0.8, true);
  EXPECT_NEAR(b.lag_pair, 0.3, 1e-12);
  EXPECT_NEAR(b.lag_hind, 0.7, 1e-12);
  for (double v : {b.lag_fore, b.lag_pair, b.lag_hind}) {
    EXPECT_GE(v, 0.0);
    EXPECT_LT(v, 1.0);
  }
}

TEST(GaitDrag, SnapsToOnePercentUnlessAskedNotTo) {
  const ApsParams a = aps(0.8, 0.8, 0.5, 0.5, 0.5, 0.5, 0.5);
  EXPECT_DOUBLE_EQ(drag_gait(a, {gait::RF, DragPart::Body}, 0.1337, true).lag_fore, 0.63);
  EXPECT_NEAR(drag_gait(a, {gait::RF, DragPart::Body}, 0.1337, false).lag_fore, 0.6337, 1e-9);
  // An off-grid lag lands on the grid when its bar is dragged.
  ApsParams off = a;
  off.lag_fore = 0.4873;
  EXPECT_DOUBLE_EQ(drag_gait(off, {gait::RF, DragPart::Body}, 0.1, true).lag_fore, 0.59);
  EXPECT_DOUBLE_EQ(drag_gait(a, {gait::LF, DragPart::End}, 0.0749, true).duty_fore, 0.57);
}

TEST(GaitDrag, EndsChangeThePairsDutyFactorWithinLimits) {
  const ApsParams a = aps(0.8, 0.8, 0.5, 0.5, 0.5, 0.5, 0.5);
  const ApsParams b = drag_gait(a, {gait::RF, DragPart::End}, 0.12, true);
  EXPECT_DOUBLE_EQ(b.duty_fore, 0.62);
  EXPECT_DOUBLE_EQ(b.duty_hind, 0.5);
  EXPECT_DOUBLE_EQ(b.lag_fore, a.lag_fore);
  EXPECT_DOUBLE_EQ(drag_gait(a, {gait::LH, DragPart::End}, 0.9, true).duty_hind, 1.0);
  EXPECT_DOUBLE_EQ(drag_gait(a, {gait::LH, DragPart::End}, -0.9, true).duty_hind, kMinDuty);
}

TEST(GaitDrag, TheStartEdgeMovesTheTouchDownAndKeepsTheLiftOff) {
  const ApsParams a = aps(0.8, 0.8, 0.5, 0.5, 0.5, 0.5, 0.5);
  double shift = 0;
  const ApsParams b = drag_gait(a, {gait::RF, DragPart::Start}, -0.1, true, true, &shift);
  EXPECT_NEAR(shift, -0.1, 1e-12);
  EXPECT_NEAR(b.lag_fore, 0.4, 1e-12);
  EXPECT_NEAR(b.duty_fore, 0.6, 1e-12);
  EXPECT_NEAR(b.lag_fore + b.duty_fore, a.lag_fore + a.duty_fore, 1e-12);  // RF's lift-off
  // Past the lift-off: the duty factor stops at its minimum.
  const ApsParams c = drag_gait(a, {gait::RF, DragPart::Start}, 0.7, true);
  EXPECT_DOUBLE_EQ(c.duty_fore, kMinDuty);
  EXPECT_NEAR(gait::wrap01(c.lag_fore + c.duty_fore), gait::wrap01(a.lag_fore + a.duty_fore), 1e-9);
}

TEST(GaitDrag, CycleHandlesScaleTheCycles) {
  const ApsParams a = aps(0.8, 0.8, 0.5, 0.5, 0.5, 0.5, 0.5);
  const ApsParams b = drag_gait(a, {gait::LF, DragPart::CycleFore}, 0.25, true, true);
  EXPECT_DOUBLE_EQ(b.cycle_fore_s, 1.0);
  EXPECT_DOUBLE_EQ(b.cycle_hind_s, 1.0);
  const ApsParams c = drag_gait(a, {gait::LH, DragPart::CycleHind}, -0.1234, true, false);
  EXPECT_DOUBLE_EQ(c.cycle_fore_s, 0.8);
  EXPECT_NEAR(c.cycle_hind_s, 0.70, 1e-12);
  EXPECT_DOUBLE_EQ(drag_gait(a, {gait::LF, DragPart::CycleFore}, -0.99, true).cycle_fore_s, kMinCycle_s);
}

TEST(GaitDrag, HitTestingFindsBodiesEndsAndGaps) {
  const ApsParams a = aps(0.8, 0.8, 0.5, 0.5, 0.5, 0.5, 0.5);
  EXPECT_EQ(hit_bar(a, gait::RF, 0.75, 0.02), DragPart::Body);
  EXPECT_EQ(hit_bar(a, gait::RF, 0.505, 0.02), DragPart::Start);
  EXPECT_EQ(hit_bar(a, gait::RF, 0.99, 0.02), DragPart::End);
  EXPECT_EQ(hit_bar(a, gait::RF, 0.25, 0.02), std::nullopt);
  // A bar across the cycle end: LH at 0.8 with duty 0.5 covers 0.8..1 and 0..0.3.
  ApsParams w = a;
  w.lag_pair = 0.8;
  EXPECT_EQ(hit_bar(w, gait::LH, 0.1, 0.02), DragPart::Body);
  EXPECT_EQ(hit_bar(w, gait::LH, 0.295, 0.02), DragPart::End);
  EXPECT_EQ(hit_bar(w, gait::LH, 0.5, 0.02), std::nullopt);
  EXPECT_NEAR(circular(touchdown_position(w, gait::RH), 0.3), 0.0, 1e-12);
}

}  // namespace
}  // namespace pronk::gui
