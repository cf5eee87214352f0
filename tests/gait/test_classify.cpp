// Gait classes, the stance diagram and the derived figures (flight phases, legs in stance).
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <string>

#include "gait/classify.h"
#include "gait/diagram.h"
#include "gait/patterns.h"
#include "gait/schedule.h"

using namespace pronk::gait;

namespace {

const ApsParams& pattern(const char* name) {
  const Pattern* p = find_pattern(name);
  EXPECT_NE(p, nullptr) << name;
  return p->aps;
}

// The phase of a leg's touch-down within the fore cycle (steady patterns).
double touchdown_phase(const ApsParams& a, int leg) {
  return stance_intervals(a)[leg].size() == 1 ? stance_intervals(a)[leg][0].start
                                              : stance_intervals(a)[leg][1].start;
}

}  // namespace

TEST(Classify, EveryBuiltinPatternIsItsGait) {
  const std::map<std::string, GaitClass> expected = {
      {"stand", GaitClass::Stand},
      {"static_walk_lateral", GaitClass::StaticWalkLateral},
      {"static_walk_diagonal", GaitClass::StaticWalkDiagonal},
      {"trot", GaitClass::Trot},
      {"flying_trot", GaitClass::FlyingTrot},
      {"pace", GaitClass::Pace},
      {"pronk", GaitClass::Pronk},
      {"bound", GaitClass::Bound},
      {"half_bound", GaitClass::HalfBound},
      {"transverse_gallop", GaitClass::TransverseGallop},
      {"rotary_gallop", GaitClass::RotaryGallop},
  };
  EXPECT_EQ(builtin_patterns().size(), expected.size());
  for (const auto& p : builtin_patterns()) {
    ASSERT_TRUE(expected.count(std::string(p.name))) << p.name;
    EXPECT_EQ(classify(p.aps), expected.at(std::string(p.name))) << p.name;
    EXPECT_TRUE(p.aps.validate().empty()) << p.name;
  }
  // Every class but "other" has a built-in pattern.
  std::map<GaitClass, int> seen;
  for (const auto& p : builtin_patterns()) ++seen[classify(p.aps)];
  EXPECT_EQ(seen.size(), 11u);
}

TEST(Classify, SymmetryAndNames) {
  EXPECT_TRUE(is_symmetrical(pattern("trot")));
  EXPECT_TRUE(is_symmetrical(pattern("static_walk_lateral")));
  EXPECT_FALSE(is_symmetrical(pattern("bound")));
  EXPECT_FALSE(is_symmetrical(pattern("transverse_gallop")));
  EXPECT_EQ(class_name(GaitClass::StaticWalkLateral), "static_walk_lateral");
  EXPECT_EQ(class_label(GaitClass::RotaryGallop), "rotary gallop");
}

TEST(Classify, SectionIVAsTrotLagsAreABound) {
  // starleth.md's note: FL = HL = 0 %, PL = 50 % is a bound under Section II-A.
  ApsParams a = pattern("flying_trot");
  a.lag_fore = a.lag_hind = 0.0;
  EXPECT_EQ(classify(a), GaitClass::Bound);
}

TEST(Classify, BoundariesAndTolerance) {
  ApsParams a = pattern("trot");
  a.lag_pair = 0.51;  // within the tolerance: still a trot
  EXPECT_EQ(classify(a), GaitClass::Trot);
  a.lag_pair = 0.0;   // PL 0 is the same as 100 %
  EXPECT_EQ(classify(a), GaitClass::Pace);
  // A symmetrical walk whose legs leave fewer than three down is not a static walk.
  a = pattern("static_walk_lateral");
  a.duty_fore = a.duty_hind = 0.6;
  EXPECT_EQ(classify(a), GaitClass::Other);
  // Unsteady patterns (a transition) are "other".
  a = pattern("trot");
  a.cycle_hind_s = 0.7;
  EXPECT_EQ(classify(a), GaitClass::Other);
  EXPECT_FALSE(is_symmetrical(a));
  EXPECT_NEAR(lag_distance(0.99, 0.01), 0.02, 1e-12);
}

TEST(Diagram, PronkHasAllFourLegsInPhase) {
  const auto iv = stance_intervals(pattern("pronk"));
  for (int leg = 1; leg < kNumLegs; ++leg) EXPECT_EQ(iv[leg], iv[LF]);
  const GaitState g = schedule_at(pattern("pronk"), 0.01);
  for (int leg = 1; leg < kNumLegs; ++leg) EXPECT_EQ(g.legs[leg].next_touchdown_s, g.legs[LF].next_touchdown_s);
}

TEST(Diagram, TrotDiagonalsInPhaseLateralsHalfACycleApart) {
  const ApsParams& a = pattern("trot");
  EXPECT_NEAR(lag_distance(touchdown_phase(a, LF), touchdown_phase(a, RH)), 0.0, 1e-12);
  EXPECT_NEAR(lag_distance(touchdown_phase(a, RF), touchdown_phase(a, LH)), 0.0, 1e-12);
  EXPECT_NEAR(lag_distance(touchdown_phase(a, LF), touchdown_phase(a, LH)), 0.5, 1e-12);
  EXPECT_NEAR(lag_distance(touchdown_phase(a, RF), touchdown_phase(a, RH)), 0.5, 1e-12);
}

TEST(Diagram, PaceLateralsInPhaseDiagonalsHalfACycleApart) {
  const ApsParams& a = pattern("pace");
  EXPECT_NEAR(lag_distance(touchdown_phase(a, LF), touchdown_phase(a, LH)), 0.0, 1e-12);
  EXPECT_NEAR(lag_distance(touchdown_phase(a, RF), touchdown_phase(a, RH)), 0.0, 1e-12);
  EXPECT_NEAR(lag_distance(touchdown_phase(a, LF), touchdown_phase(a, RH)), 0.5, 1e-12);
  EXPECT_NEAR(lag_distance(touchdown_phase(a, RF), touchdown_phase(a, LH)), 0.5, 1e-12);
}

TEST(Diagram, BarsWrapAtTheCycleEnd) {
  const auto iv = stance_intervals(pattern("static_walk_lateral"));
  // RH touches down at PL + HL = 1.25 == 0.25 and stays 0.77: [0.25, 1) and [0, 0.02).
  ASSERT_EQ(iv[RH].size(), 2u);
  EXPECT_NEAR(iv[RH][0].start, 0.0, 1e-12);
  EXPECT_NEAR(iv[RH][0].end, 0.02, 1e-12);
  EXPECT_NEAR(iv[RH][1].start, 0.25, 1e-12);
  EXPECT_NEAR(iv[RH][1].end, 1.0, 1e-12);
  ASSERT_EQ(iv[LF].size(), 1u);
  EXPECT_EQ(iv[LF][0], (Interval{0.0, 0.77}));
  // Each leg's bars add up to its duty factor.
  for (const auto& bars : iv) {
    double sum = 0.0;
    for (const auto& b : bars) sum += b.end - b.start;
    EXPECT_NEAR(sum, 0.77, 1e-12);
  }
}

TEST(Figures, FlyingTrotHasTwoFlightPhasesAWalkingTrotNone) {
  const GaitFigures flying = gait_figures(pattern("flying_trot"));  // duty 0.3
  EXPECT_EQ(flying.flight_phases_per_cycle, 2.0);
  EXPECT_NEAR(flying.flight_fraction, 0.4, 1e-12);   // 2 x (0.5 - 0.3)
  EXPECT_EQ(flying.min_legs_in_stance, 0);
  EXPECT_EQ(flying.max_legs_in_stance, 2);
  const GaitFigures walking = gait_figures(pattern("trot"));  // duty 0.5
  EXPECT_EQ(walking.flight_phases_per_cycle, 0.0);
  EXPECT_EQ(walking.flight_fraction, 0.0);
  EXPECT_EQ(walking.min_legs_in_stance, 2);
}

TEST(Figures, PronkAndBoundFlights) {
  const GaitFigures pronk = gait_figures(pattern("pronk"));  // duty 0.5, all in phase
  EXPECT_EQ(pronk.flight_phases_per_cycle, 1.0);
  EXPECT_NEAR(pronk.flight_fraction, 0.5, 1e-12);
  EXPECT_EQ(pronk.max_legs_in_stance, 4);
  const GaitFigures bound = gait_figures(pattern("bound"));  // duty 0.4, PL 0.5
  EXPECT_EQ(bound.flight_phases_per_cycle, 2.0);
  EXPECT_NEAR(bound.flight_fraction, 0.2, 1e-12);
}

TEST(Figures, StaticWalkAlwaysHasThreeLegsDown) {
  const GaitFigures f = gait_figures(pattern("static_walk_lateral"));
  EXPECT_EQ(f.min_legs_in_stance, 3);
  EXPECT_EQ(f.max_legs_in_stance, 4);
  EXPECT_EQ(f.flight_fraction, 0.0);
}

TEST(Figures, StanceProfileMatchesTheSchedule) {
  const ApsParams& a = pattern("transverse_gallop");
  const auto profile = stance_profile(a, 0.0, 3.0 * a.cycle_fore_s);
  ASSERT_FALSE(profile.empty());
  EXPECT_EQ(profile.front().start_s, 0.0);
  EXPECT_EQ(profile.back().end_s, 3.0 * a.cycle_fore_s);
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto& s = profile[i];
    if (i > 0) {
      EXPECT_EQ(s.start_s, profile[i - 1].end_s);
    }
    for (double f : {0.1, 0.5, 0.9}) {
      const GaitState g = schedule_at(a, s.start_s + f * (s.end_s - s.start_s));
      EXPECT_EQ(g.legs_in_stance(), s.count);
    }
  }
}

TEST(Figures, StanceMaskIsTheSchedulesStance) {
  for (ApsParams a : {pattern("transverse_gallop"), pattern("trot"), pattern("pronk"), pattern("static_walk_lateral")}) {
    for (double hind : {a.cycle_fore_s, 0.55, 0.05, 60.0}) {
      a.cycle_hind_s = hind;
      for (int k = 0; k < 5000; ++k) {
        const double t = k * 0.00731;
        const GaitState g = schedule_at(a, t);
        unsigned mask = 0;
        for (int leg = 0; leg < kNumLegs; ++leg) mask |= g.in_stance(leg) ? 1u << leg : 0u;
        ASSERT_EQ(stance_mask_at(a, t), mask) << "t " << t << " D_h " << hind;
      }
    }
  }
}

TEST(Figures, ExtremeCycleRatioIsQuick) {
  // 1200 hind cycles per fore cycle over 100 fore cycles: ~500000 touch-downs and lift-offs.
  ApsParams a = pattern("trot");
  a.cycle_fore_s = 60.0;
  a.cycle_hind_s = 0.05;
  const auto t0 = std::chrono::steady_clock::now();
  const GaitFigures f = gait_figures(a);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // A trot keeps one leg of each pair down, whatever the two clocks do.
  EXPECT_EQ(f.flight_fraction, 0.0);
  EXPECT_GE(f.min_legs_in_stance, 2);
  // Generous for a sanitizer build on a busy machine; a hang (as 1e300 s once was) fails.
  EXPECT_LT(s, 2.0) << "gait_figures took " << s << " s";
}

TEST(Figures, UnsteadyPatternAveragesOverManyCycles) {
  ApsParams a = pattern("pronk");
  a.cycle_hind_s = 0.55;  // the hind pair drifts against the fore pair
  const GaitFigures f = gait_figures(a);
  EXPECT_NEAR(f.window_s, 100 * a.cycle_fore_s, 1e-12);
  EXPECT_GT(f.flight_fraction, 0.0);
  EXPECT_LT(f.flight_fraction, 0.5);
}
