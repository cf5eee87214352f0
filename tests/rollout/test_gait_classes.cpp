// The gait classes read from measured footfalls alone: synthetic footfalls of a pattern
// read as its class, feet landing a few milliseconds either side of LF still make a pronk,
// measured flight splits the trot from the flying trot, and a roll-out that changes gait
// lists its classes in order, leaving out a class held for a single stride.
#include <gtest/gtest.h>

#include "gait/patterns.h"
#include "rollout/gait_classes.h"

using namespace pronk;
using namespace pronk::rollout;

namespace {

// Appends `cycles` strides of `aps` from `t0` (stance from each touch-down for duty * D),
// each leg's touch-down moved by `late_s[leg]`; returns the time after the last stride.
double append(std::array<LegFootfalls, 4>& legs, const gait::ApsParams& aps, double t0, int cycles,
              std::array<double, 4> late_s = {}) {
  const double D = aps.cycle_fore_s;
  const std::array<double, 4> lag = {0.0, aps.lag_fore, aps.lag_pair, aps.lag_pair + aps.lag_hind};
  const std::array<double, 4> duty = {aps.duty_fore, aps.duty_fore, aps.duty_hind, aps.duty_hind};
  for (int k = 0; k < cycles; ++k)
    for (int leg = 0; leg < 4; ++leg) {
      const double td = t0 + (k + gait::wrap01(lag[leg])) * D + late_s[leg];
      legs[leg].touchdowns_s.push_back(td);
      legs[leg].liftoffs_s.push_back(td + duty[leg] * D);
    }
  return t0 + cycles * D;
}

RolloutMetrics metrics_of(const std::array<LegFootfalls, 4>& legs) {
  RolloutMetrics m;
  m.legs = legs;
  return m;
}

gait::ApsParams pattern(const char* name) { return gait::find_pattern(name)->aps; }

}  // namespace

TEST(GaitClasses, SyntheticFootfallsReadAsTheirPattern) {
  for (const char* name : {"trot", "flying_trot", "pace", "pronk", "bound", "static_walk_lateral", "transverse_gallop",
                           "rotary_gallop"}) {
    std::array<LegFootfalls, 4> legs;
    append(legs, pattern(name), 0.0, 8);
    const auto strides = measured_strides(legs, 0.0, 100.0);
    ASSERT_GE(strides.size(), 6u) << name;
    // The first stride lacks the stances begun before the data, the last the hind legs' next touch-downs.
    for (std::size_t k = 1; k + 1 < strides.size(); ++k) {
      EXPECT_TRUE(strides[k].complete) << name;
      EXPECT_EQ(strides[k].gait_class, gait::classify(pattern(name))) << name << " stride " << k;
      EXPECT_NEAR(strides[k].aps.duty_fore, pattern(name).duty_fore, 1e-9) << name;
      EXPECT_NEAR(strides[k].aps.cycle_fore_s, pattern(name).cycle_fore_s, 1e-9) << name;
    }
    EXPECT_EQ(gait_classes_seen(metrics_of(legs)), std::vector<std::string>{std::string(gait::class_name(gait::classify(pattern(name))))})
        << name;
  }
}

TEST(GaitClasses, FeetLandingEitherSideOfLfStillPronk) {
  std::array<LegFootfalls, 4> legs;
  double t = 0.0;
  // RF and the hind legs a few milliseconds before LF in some strides, after it in others.
  for (int k = 0; k < 8; ++k) {
    const double s = (k % 2 ? 1.0 : -1.0) * 0.004;
    t = append(legs, pattern("pronk"), t, 1, {0.0, s, -s, s});
  }
  const auto strides = measured_strides(legs, 0.0, 100.0);
  ASSERT_GE(strides.size(), 6u);
  for (std::size_t k = 0; k + 1 < strides.size(); ++k) EXPECT_EQ(strides[k].gait_class, gait::GaitClass::Pronk) << k;
}

TEST(GaitClasses, MeasuredFlightSplitsTheTrot) {
  // A planned trot (duty 0.5) whose feet leave 6 % of a stride before the others land
  // flies as measured; 1 % is a late touch-down, still a trot.
  for (double early : {0.06, 0.01}) {
    gait::ApsParams a = pattern("trot");
    a.duty_fore = a.duty_hind = 0.5 - early;
    std::array<LegFootfalls, 4> legs;
    append(legs, a, 0.0, 8);
    const auto strides = measured_strides(legs, 0.0, 100.0);
    ASSERT_GE(strides.size(), 6u);
    EXPECT_NEAR(strides[2].flight_fraction, 2 * early, 1e-9);
    EXPECT_EQ(strides[2].gait_class, early > kMinMeasuredFlight / 2 ? gait::GaitClass::FlyingTrot : gait::GaitClass::Trot)
        << early;
  }
}

TEST(GaitClasses, AGaitChangeListsTheClassesInOrder) {
  std::array<LegFootfalls, 4> legs;
  double t = append(legs, pattern("trot"), 0.0, 4);
  t = append(legs, pattern("pronk"), t, 1);   // a single stride: not a gait the roll-out ran
  t = append(legs, pattern("trot"), t, 3);
  t = append(legs, pattern("pronk"), t, 5);
  t = append(legs, pattern("trot"), t, 4);
  EXPECT_EQ(gait_classes_seen(metrics_of(legs)), (std::vector<std::string>{"trot", "pronk", "trot"}));
  EXPECT_EQ(gait_classes_seen(metrics_of(legs), 1).size(), 5u);
  EXPECT_TRUE(gait_classes_seen(RolloutMetrics{}).empty());
}

TEST(GaitClasses, ASlowWalksSingleStrideCounts) {
  gait::ApsParams walk = pattern("static_walk_lateral");
  walk.cycle_fore_s = walk.cycle_hind_s = 2.5;
  std::array<LegFootfalls, 4> legs;
  // Of three walk strides one is whole: the first lacks the stances begun before the
  // data, and the last one's RH lands in the trot.
  double t = append(legs, walk, 0.0, 3);
  t = append(legs, pattern("trot"), t, 6);
  EXPECT_EQ(gait_classes_seen(metrics_of(legs)), (std::vector<std::string>{"static_walk_lateral", "trot"}));
  EXPECT_EQ(gait_classes_seen(metrics_of(legs), 2, 1e9), (std::vector<std::string>{"trot"}));
}
