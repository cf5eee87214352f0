// Gait transitions of the GaitClock: the blend reaches the target pattern after the
// requested strides, every leg's phase moves continuously on the way, the hind pair
// re-phases through its own period, and the lags move the shorter way round.
#include <gtest/gtest.h>

#include <cmath>

#include "gait/patterns.h"
#include "gait/schedule.h"
#include "gait/transition.h"

using namespace pronk::gait;

namespace {

// Distance of two phases on the cycle.
double phase_distance(double a, double b) { return std::abs(lag_difference(a, b)); }

double pair_offset(const GaitClock& c) { return wrap01(c.fore_phase() - c.hind_phase()); }

constexpr double kTick = 0.0025;

}  // namespace

TEST(Transition, LagDifferenceTakesTheShorterWay) {
  EXPECT_DOUBLE_EQ(lag_difference(0.1, 0.3), 0.2);
  EXPECT_DOUBLE_EQ(lag_difference(0.9, 0.1), 0.2);   // forward across the wrap
  EXPECT_DOUBLE_EQ(lag_difference(0.1, 0.9), -0.2);
  EXPECT_DOUBLE_EQ(lag_difference(0.0, 1.0), 0.0);   // a pace's PL 1 is PL 0
  // Half a cycle is a tie, and it goes backwards whatever rounding left behind.
  EXPECT_DOUBLE_EQ(lag_difference(0.0, 0.5), -0.5);
  EXPECT_DOUBLE_EQ(lag_difference(0.5, 0.0), -0.5);
  EXPECT_NEAR(lag_difference(1e-12, 0.5), -0.5, 1e-9);
  EXPECT_NEAR(lag_difference(0.5, 1e-12), -0.5, 1e-9);
  EXPECT_NEAR(lag_difference(1.0 - 1e-12, 0.5), -0.5, 1e-9);
}

// Trot -> pronk -> trot: both times the hind pair re-phases the same way (it runs faster),
// though the first transition leaves the pair offset a rounding error away from 0.
TEST(Transition, ConsecutiveTransitionsTurnTheSameWay) {
  const ApsParams trot = find_pattern("trot")->aps, pronk = find_pattern("pronk")->aps;
  GaitClock clock(trot);
  clock.advance(0.3);
  for (const ApsParams& to : {pronk, trot, pronk}) {
    clock.begin_transition(to, 2.0);
    clock.advance(kTick);
    EXPECT_LT(clock.params().cycle_hind_s, clock.params().cycle_fore_s);
    while (clock.in_transition()) clock.advance(kTick);
    EXPECT_NEAR(phase_distance(pair_offset(clock), wrap01(to.lag_pair)), 0.0, 1e-9);
  }
}

TEST(Transition, BlendInterpolatesDurationsDutiesAndLags) {
  ApsParams a = find_pattern("trot")->aps, b = find_pattern("bound")->aps;
  a.lag_fore = 0.9;
  b.lag_fore = 0.1;
  const RephasePlan plan = plan_rephase(a, wrap01(a.lag_pair), b, Rephase::KeepLf);
  const ApsParams m = blend_aps(a, b, 0.5, plan);
  EXPECT_DOUBLE_EQ(m.cycle_fore_s, 0.5 * (a.cycle_fore_s + b.cycle_fore_s));
  EXPECT_DOUBLE_EQ(m.duty_hind, 0.5 * (a.duty_hind + b.duty_hind));
  EXPECT_NEAR(m.lag_fore, 0.0, 1e-12);   // 0.9 -> 1.0 == 0.0 -> 0.1, not through 0.5
  EXPECT_EQ(blend_aps(a, b, 1.0, plan), b);
  EXPECT_EQ(blend_aps(a, b, 0.0, plan).duty_fore, a.duty_fore);
}

// Trot -> bound over three strides at the controller's 400 Hz: after three blended fore
// cycles the clock runs the bound exactly, with its pair lag, and no leg's phase jumped.
TEST(Transition, TrotToBoundArrivesAfterTheStridesWithoutAPhaseJump) {
  const ApsParams trot = find_pattern("trot")->aps;
  ApsParams bound = find_pattern("bound")->aps;
  bound.lag_pair = 0.27;
  GaitClock clock(trot);
  for (int k = 0; k < 150; ++k) clock.advance(kTick);
  const std::int64_t cycles0 = clock.fore_cycles();
  const double phase0 = clock.fore_phase();
  clock.begin_transition(bound, 3.0);
  ASSERT_TRUE(clock.in_transition());
  EXPECT_EQ(clock.target(), bound);
  GaitState before = clock.state();
  double last_progress = 0.0;
  bool hind_ran_own_period = false;
  int ticks = 0;
  while (clock.in_transition()) {
    ASSERT_LT(++ticks, 100000);
    clock.advance(kTick);
    const GaitState now = clock.state();
    // A phase moves by the tick's share of a cycle and a little more for the lags'
    // drift: never by a jump (a lag of 0.5 moved in one go would be 0.5).
    for (int leg = 0; leg < kNumLegs; ++leg)
      EXPECT_LT(phase_distance(before.legs[leg].cycle_phase, now.legs[leg].cycle_phase), 0.02) << "leg " << leg;
    if (clock.in_transition()) {
      EXPECT_GT(clock.transition_progress(), last_progress);
      last_progress = clock.transition_progress();
      hind_ran_own_period |= std::abs(clock.params().cycle_hind_s - clock.params().cycle_fore_s) > 0.01;
      EXPECT_NEAR(clock.params().lag_pair, pair_offset(clock), 1e-12);
    }
    before = now;
  }
  EXPECT_TRUE(hind_ran_own_period);
  EXPECT_EQ(clock.params(), bound);
  // Three fore cycles from where the transition began (within one tick).
  const double strides = static_cast<double>(clock.fore_cycles() - cycles0) + clock.fore_phase() - phase0;
  EXPECT_NEAR(strides, 3.0, kTick / bound.cycle_fore_s + 1e-9);
  // The pair offset is the bound's pair lag, and stays so.
  EXPECT_NEAR(phase_distance(pair_offset(clock), 0.27), 0.0, 1e-9);
  for (int k = 0; k < 1000; ++k) clock.advance(kTick);
  EXPECT_NEAR(phase_distance(pair_offset(clock), 0.27), 0.0, 1e-9);
}

// The hind pair takes the shorter way: from PL 0.5 to 0.4 it speeds up (its offset
// shrinks, D_h < D_f), to 0.6 it slows down.
TEST(Transition, HindPairRephasesTheShorterWay) {
  const ApsParams trot = find_pattern("trot")->aps;
  for (double target_lag : {0.4, 0.6}) {
    ApsParams to = trot;
    to.lag_pair = target_lag;
    GaitClock clock(trot);
    clock.advance(0.1);
    clock.begin_transition(to, 2.0);
    clock.advance(kTick);
    if (target_lag < 0.5)
      EXPECT_LT(clock.params().cycle_hind_s, clock.params().cycle_fore_s);
    else
      EXPECT_GT(clock.params().cycle_hind_s, clock.params().cycle_fore_s);
    while (clock.in_transition()) clock.advance(kTick);
    EXPECT_NEAR(phase_distance(pair_offset(clock), target_lag), 0.0, 1e-9);
  }
}

// A new target during a transition starts from the blend; set_params ends it at once.
TEST(Transition, RetargetingAndSetParams) {
  const ApsParams trot = find_pattern("trot")->aps;
  const ApsParams pronk = find_pattern("pronk")->aps;
  const ApsParams pace = find_pattern("pace")->aps;
  GaitClock clock(trot);
  clock.begin_transition(pronk, 4.0);
  for (int k = 0; k < 200; ++k) clock.advance(kTick);
  const ApsParams mid = clock.params();
  EXPECT_GT(clock.transition_progress(), 0.0);
  clock.begin_transition(pace, 2.0);
  EXPECT_NEAR(clock.params().duty_fore, mid.duty_fore, 1e-12);   // no jump at the retarget
  EXPECT_NEAR(clock.params().cycle_fore_s, mid.cycle_fore_s, 1e-12);
  EXPECT_LT(clock.transition_progress(), 1e-12);
  while (clock.in_transition()) clock.advance(kTick);
  EXPECT_EQ(clock.params(), pace);
  EXPECT_NEAR(phase_distance(pair_offset(clock), wrap01(pace.lag_pair)), 0.0, 1e-9);

  clock.begin_transition(trot, 3.0);
  clock.advance(0.1);
  clock.set_params(pronk);
  EXPECT_FALSE(clock.in_transition());
  EXPECT_EQ(clock.params(), pronk);
  EXPECT_NEAR(phase_distance(pair_offset(clock), 0.0), 0.0, 1e-12);   // set_params puts PL where it says
  // Zero strides is an immediate change; bad targets change nothing.
  clock.begin_transition(trot, 0.0);
  EXPECT_FALSE(clock.in_transition());
  EXPECT_EQ(clock.params(), trot);
  ApsParams bad = pronk;
  bad.duty_fore = 2.0;
  EXPECT_THROW(clock.begin_transition(bad, 2.0), std::invalid_argument);
  EXPECT_THROW(clock.begin_transition(pronk, std::nan("")), std::invalid_argument);
  EXPECT_FALSE(clock.in_transition());
  EXPECT_EQ(clock.params(), trot);
}

// Least movement: the plan reaches the same relative phases as KeepLf (the lags' changes
// agree round the cycle, and the pair offset moves by fore - hind shift to the same
// place). Into a walk it moves the legs no more than KeepLf; into a dynamic gait the hind
// pair only catches up (pair offset change <= 0: fore - hind shift), the long way round
// if need be. On bound -> trot LF moves too, and the clock arrives with every leg where
// the trot has it.
TEST(Transition, LeastMovementPlansSmallShiftsToTheSamePhases) {
  const ApsParams bound = [] {
    ApsParams a = find_pattern("bound")->aps;
    a.lag_pair = 0.27;
    return a;
  }();
  const ApsParams trot = find_pattern("trot")->aps;
  const ApsParams walk = find_pattern("static_walk_lateral")->aps;   // duty 0.77, PL 0.75
  auto squares = [](const RephasePlan& p) {
    const double f = p.fore_shift, h = p.hind_shift;
    return f * f + (f - p.lag_fore_change) * (f - p.lag_fore_change) + h * h +
           (h - p.lag_hind_change) * (h - p.lag_hind_change);
  };
  for (const auto& [from, to] : {std::pair{bound, trot}, std::pair{trot, bound}, std::pair{trot, find_pattern("pronk")->aps},
                                 std::pair{trot, walk}, std::pair{bound, walk}}) {
    const RephasePlan keep = plan_rephase(from, from.lag_pair, to, Rephase::KeepLf);
    const RephasePlan least = plan_rephase(from, from.lag_pair, to, Rephase::LeastMovement);
    EXPECT_EQ(keep.fore_shift, 0.0);
    EXPECT_NEAR(phase_distance(wrap01(keep.lag_fore_change), wrap01(least.lag_fore_change)), 0.0, 1e-12);
    EXPECT_NEAR(phase_distance(wrap01(keep.lag_hind_change), wrap01(least.lag_hind_change)), 0.0, 1e-12);
    EXPECT_NEAR(phase_distance(wrap01(keep.fore_shift - keep.hind_shift), wrap01(least.fore_shift - least.hind_shift)),
                0.0, 1e-12);
    const bool walks = std::min(to.duty_fore, to.duty_hind) >= kWalkDutyFactor;
    if (walks)
      EXPECT_LE(squares(least), squares(keep) + 1e-12);
    else
      EXPECT_LE(least.fore_shift - least.hind_shift, 1e-9);   // the hind pair catches up
  }
  // Trot -> walk: the shorter way, the hind pair dropping back by a quarter.
  const RephasePlan to_walk = plan_rephase(trot, trot.lag_pair, walk, Rephase::LeastMovement);
  EXPECT_NEAR(to_walk.fore_shift - to_walk.hind_shift, 0.25, 1e-9);
  // Bound -> trot: the long way, 0.77 forward instead of 0.23 back, spread over both clocks.
  const RephasePlan least = plan_rephase(bound, bound.lag_pair, trot, Rephase::LeastMovement);
  EXPECT_NEAR(least.fore_shift - least.hind_shift, -0.77, 1e-9);
  EXPECT_GT(std::abs(least.fore_shift), 0.05);   // LF moves as well

  GaitClock clock(bound);
  clock.advance(0.2);
  const double fore_before = clock.fore_phase() + clock.fore_cycles();
  clock.begin_transition(trot, 2.0, Rephase::LeastMovement);
  while (clock.in_transition()) clock.advance(kTick);
  EXPECT_EQ(clock.params(), trot);
  EXPECT_NEAR(phase_distance(pair_offset(clock), 0.5), 0.0, 1e-9);
  // LF's clock ran its blended cycles plus the planned shift (within one tick's drift).
  const double fore_after = clock.fore_phase() + clock.fore_cycles();
  EXPECT_NEAR(fore_after - fore_before, 2.0 + least.fore_shift, 2 * kTick / bound.cycle_fore_s);
  // The schedule's legs are where the trot puts them relative to LF.
  const GaitState g = clock.state();
  EXPECT_NEAR(phase_distance(g.legs[LF].cycle_phase - g.legs[RF].cycle_phase, 0.5), 0.0, 1e-9);
}
