// The gait schedule: stance fractions, touch-down times from the lags, the hind clock's
// own period, and the live-editable GaitClock against the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gait/patterns.h"
#include "gait/schedule.h"

using namespace pronk::gait;

namespace {

struct LegEvents {
  std::vector<double> touchdowns, liftoffs;
  double stance_time = 0.0;
};

// Walks one leg's schedule from event to event with next_touchdown_s / next_liftoff_s,
// checking at each stretch's midpoint that the state agrees, and sums its stance time.
LegEvents walk_events(const ApsParams& a, int leg, double t_end) {
  LegEvents ev;
  double t = 0.0;
  while (t < t_end) {
    const LegSchedule s = schedule_at(a, t).legs[leg];
    const double next = s.state == LegState::Stance ? s.next_liftoff_s : s.next_touchdown_s;
    EXPECT_GT(next, t);
    const LegSchedule mid = schedule_at(a, 0.5 * (t + next)).legs[leg];
    EXPECT_EQ(mid.state, s.state) << "leg " << leg << " t " << t;
    const double stop = std::min(next, t_end);
    if (s.state == LegState::Stance) {
      ev.stance_time += stop - t;
      if (next <= t_end) ev.liftoffs.push_back(next);
    } else if (next <= t_end) {
      ev.touchdowns.push_back(next);
    }
    // Step a hair past the event so the next query sees the new state.
    t = next + 1e-12;
  }
  return ev;
}

ApsParams unsteady() {
  ApsParams a;
  a.cycle_fore_s = 0.6;
  a.cycle_hind_s = 0.75;
  a.duty_fore = 0.45;
  a.duty_hind = 0.35;
  a.lag_fore = 0.2;
  a.lag_pair = 0.3;
  a.lag_hind = 0.6;
  return a;
}

}  // namespace

TEST(Schedule, LfTouchesDownAtZeroAndPhasesAreInRange) {
  for (const auto& p : builtin_patterns()) {
    const GaitState g = schedule_at(p.aps, 0.0);
    EXPECT_EQ(g.legs[LF].state, LegState::Stance) << p.name;
    EXPECT_EQ(g.legs[LF].phase, 0.0) << p.name;
    for (double t = 0.0; t < 3.0 * p.aps.cycle_fore_s; t += 0.0137)
      for (const auto& l : schedule_at(p.aps, t).legs) {
        EXPECT_GE(l.phase, 0.0);
        EXPECT_LT(l.phase, 1.0);
      }
  }
}

TEST(Schedule, StanceFractionOverManyCyclesIsTheDutyFactor) {
  std::vector<ApsParams> cases;
  for (const auto& p : builtin_patterns()) cases.push_back(p.aps);
  cases.push_back(unsteady());
  for (const auto& a : cases) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double cycle = is_fore(leg) ? a.cycle_fore_s : a.cycle_hind_s;
      const double duty = is_fore(leg) ? a.duty_fore : a.duty_hind;
      // A whole number of the leg's cycles starting at t = 0.
      const double t_end = 200.0 * cycle;
      const LegEvents ev = walk_events(a, leg, t_end);
      EXPECT_NEAR(ev.stance_time / t_end, duty, 1e-9) << "leg " << kLegNames[leg];
    }
  }
}

TEST(Schedule, TouchdownsFollowTheLags) {
  const ApsParams a = unsteady();
  const double offsets[kNumLegs] = {0.0, a.lag_fore * a.cycle_fore_s, a.lag_pair * a.cycle_fore_s,
                                    a.lag_pair * a.cycle_fore_s + a.lag_hind * a.cycle_hind_s};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double cycle = is_fore(leg) ? a.cycle_fore_s : a.cycle_hind_s;
    const double duty = is_fore(leg) ? a.duty_fore : a.duty_hind;
    const LegEvents ev = walk_events(a, leg, 30.0);
    ASSERT_GT(ev.touchdowns.size(), 20u);
    // Every touch-down is offset + k D, and every lift-off DF D after one.
    for (double td : ev.touchdowns) {
      const double k = (td - offsets[leg]) / cycle;
      EXPECT_NEAR(k, std::round(k), 1e-9) << kLegNames[leg] << " td " << td;
    }
    for (double lo : ev.liftoffs) {
      const double k = (lo - offsets[leg] - duty * cycle) / cycle;
      EXPECT_NEAR(k, std::round(k), 1e-9) << kLegNames[leg] << " lo " << lo;
    }
    // The hind pair repeats with D_h, not D_f.
    for (std::size_t i = 1; i < ev.touchdowns.size(); ++i)
      EXPECT_NEAR(ev.touchdowns[i] - ev.touchdowns[i - 1], cycle, 1e-9);
  }
}

TEST(Schedule, FirstTouchdownsAtTheLags) {
  // RF at FL, LH at PL, RH at PL + HL (hind clock): the paper's definitions, read directly.
  ApsParams a = unsteady();
  const GaitState g = schedule_at(a, 1e-9);
  EXPECT_NEAR(g.legs[RF].next_touchdown_s, a.lag_fore * a.cycle_fore_s, 1e-9);
  EXPECT_NEAR(g.legs[LH].next_touchdown_s, a.lag_pair * a.cycle_fore_s, 1e-9);
  EXPECT_NEAR(g.legs[RH].next_touchdown_s, a.lag_pair * a.cycle_fore_s + a.lag_hind * a.cycle_hind_s, 1e-9);
  EXPECT_NEAR(g.legs[LF].next_liftoff_s, a.duty_fore * a.cycle_fore_s, 1e-9);
}

TEST(Schedule, PhaseIsLinearInTimeWithinAState) {
  const ApsParams a = find_pattern("trot")->aps;
  // LF stance lasts 0.4 s: stance phase 0.25 at 0.1 s; swing phase 0.5 at 0.6 s.
  EXPECT_NEAR(schedule_at(a, 0.1).legs[LF].phase, 0.25, 1e-12);
  const LegSchedule s = schedule_at(a, 0.6).legs[LF];
  EXPECT_EQ(s.state, LegState::Swing);
  EXPECT_NEAR(s.phase, 0.5, 1e-12);
  EXPECT_NEAR(s.next_touchdown_s, 0.8, 1e-12);
  EXPECT_NEAR(s.next_liftoff_s, 1.2, 1e-12);
}

TEST(GaitClock, AgreesWithTheClosedFormForConstantParameters) {
  for (const ApsParams& a : {find_pattern("static_walk_lateral")->aps, find_pattern("bound")->aps, unsteady()}) {
    GaitClock clock(a);
    const double dt = 0.0025;
    for (int k = 1; k <= 8000; ++k) {   // 20 s at 400 Hz
      clock.advance(dt);
      const GaitState c = clock.state();
      const GaitState e = schedule_at(a, k * dt);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        // Near an event rounding may put the two on either side; compare cycle phases.
        const double d = std::abs(c.legs[leg].cycle_phase - e.legs[leg].cycle_phase);
        ASSERT_LT(std::min(d, 1.0 - d), 1e-9) << "leg " << leg << " tick " << k;
      }
    }
    EXPECT_EQ(clock.fore_cycles(), static_cast<long>(std::floor(20.0 / a.cycle_fore_s + 1e-9)));
  }
}

TEST(GaitClock, ChangingDurationsChangesTheRateNotThePhase) {
  ApsParams a = find_pattern("trot")->aps;
  GaitClock clock(a);
  for (int k = 0; k < 100; ++k) clock.advance(0.0025);  // 0.25 s: phase 0.3125
  const double fore = clock.fore_phase(), hind = clock.hind_phase();
  a.cycle_fore_s = a.cycle_hind_s = 0.5;
  clock.set_params(a);
  EXPECT_EQ(clock.fore_phase(), fore);
  EXPECT_EQ(clock.hind_phase(), hind);
  clock.advance(0.05);  // now 0.1 cycle per 0.05 s
  EXPECT_NEAR(clock.fore_phase(), fore + 0.1, 1e-12);
  EXPECT_NEAR(clock.hind_phase(), hind + 0.1, 1e-12);
}

TEST(GaitClock, ChangingThePairLagShiftsOnlyTheHindClock) {
  ApsParams a = find_pattern("bound")->aps;  // PL 0.5, D 0.5 s
  GaitClock clock(a);
  clock.advance(0.1);
  const double lh_td = clock.state().legs[LH].next_touchdown_s;
  const double lf_td = clock.state().legs[LF].next_touchdown_s;
  a.lag_pair = 0.6;
  clock.set_params(a);
  EXPECT_NEAR(clock.state().legs[LH].next_touchdown_s, lh_td + 0.1 * a.cycle_fore_s, 1e-12);
  EXPECT_EQ(clock.state().legs[LF].next_touchdown_s, lf_td);
  // And the result is the closed form of the new parameters.
  const double d = std::abs(clock.state().legs[LH].cycle_phase - schedule_at(a, 0.1).legs[LH].cycle_phase);
  EXPECT_LT(std::min(d, 1.0 - d), 1e-12);
}

TEST(GaitClock, RejectsInvalidParametersAndKeepsTheOld) {
  ApsParams a;
  GaitClock clock(a);
  ApsParams bad = a;
  bad.duty_fore = 1.5;
  EXPECT_THROW(clock.set_params(bad), std::invalid_argument);
  EXPECT_EQ(clock.params(), a);
  EXPECT_THROW(GaitClock{bad}, std::invalid_argument);
  EXPECT_THROW(clock.advance(-1.0), std::invalid_argument);
  EXPECT_THROW(clock.advance(std::nan("")), std::invalid_argument);
}

TEST(GaitClock, IsCopyableAndCopiesRunIdentically) {
  GaitClock a(unsteady());
  a.advance(1.234);
  GaitClock b = a;
  for (int k = 0; k < 1000; ++k) {
    a.advance(0.0025);
    b.advance(0.0025);
  }
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.state(), b.state());
}
