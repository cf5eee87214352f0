// The gait family's arithmetic (issue 12 items 3 and 5): which parameter set a speed
// picks, the interpolation between two members of one gait class, the switch with its
// hysteresis between classes, the validation of a family, and the command's speed
// schedule.
#include <gtest/gtest.h>

#include <cmath>

#include "gait/patterns.h"
#include "param/blend.h"
#include "rollout/setup.h"

using namespace pronk;
using namespace pronk::rollout;

namespace {

FamilyMember member(const char* pattern, double speed, double kp_pitch = 100.0) {
  FamilyMember m;
  m.name = pattern;
  m.speed_mps = speed;
  m.gait = gait::find_pattern(pattern)->aps;
  m.control.vmc.pitch.kp = kp_pitch;
  return m;
}

// walk 0.1 | trot 0.2 and trot 0.4 (one class: interpolated) | pronk 0.6
GaitFamily family() {
  GaitFamily f;
  f.members = {member("static_walk_lateral", 0.1), member("trot", 0.2, 100.0), member("trot", 0.4, 200.0),
               member("pronk", 0.6)};
  f.members[2].gait.cycle_fore_s = f.members[2].gait.cycle_hind_s = 0.6;
  return f;
}

}  // namespace

TEST(GaitFamily, OneClassIsInterpolatedBySpeed) {
  const GaitFamily f = family();
  const FamilyPick p = f.pick(0.25);
  EXPECT_NEAR(p.position, 1.25, 1e-12);
  EXPECT_NEAR(p.gait.cycle_fore_s, 0.8 + 0.25 * (0.6 - 0.8), 1e-12);
  EXPECT_NEAR(p.control.vmc.pitch.kp, 125.0, 1e-9);
  EXPECT_EQ(p.name, "trot");
  // Outside the family's speeds the nearest end.
  EXPECT_EQ(f.pick(-1.0).position, 0.0);
  EXPECT_TRUE(f.pick(0.0).gait == f.members[0].gait);
  EXPECT_EQ(f.pick(2.0).position, 3.0);
  EXPECT_TRUE(f.pick(2.0).gait == f.members[3].gait);
}

TEST(GaitFamily, ClassesSwitchPastTheMiddleWithHysteresis) {
  const GaitFamily f = family();   // walk 0.1 | trot 0.2: middle 0.15, band 0.01
  EXPECT_EQ(f.position(0.149), 0.0);
  EXPECT_EQ(f.position(0.151), 1.0);
  // From the walk the trot needs 0.16; from the trot the walk needs below 0.14.
  EXPECT_EQ(f.position(0.155, 0.0), 0.0);
  EXPECT_EQ(f.position(0.161, 0.0), 1.0);
  EXPECT_EQ(f.position(0.145, 1.0), 1.0);
  EXPECT_EQ(f.position(0.139, 1.0), 0.0);
  // trot 0.4 | pronk 0.6: middle 0.5, band 0.02; never a blend of the two classes.
  EXPECT_EQ(f.position(0.51, 2.0), 2.0);
  EXPECT_EQ(f.position(0.53, 2.0), 3.0);
  EXPECT_EQ(f.position(0.49, 3.0), 3.0);
  EXPECT_EQ(f.position(0.47, 3.0), 2.0);
  EXPECT_TRUE(f.at(3.0).gait == f.members[3].gait);
  EXPECT_EQ(f.at(3.0).name, "pronk");
}

TEST(GaitFamily, ValidationNamesTheMember) {
  GaitFamily f = family();
  EXPECT_TRUE(f.validate().empty());
  f.members[2].speed_mps = 0.2;   // not above the member before
  f.members[3].gait.duty_fore = 0.0;
  f.blend_strides = -1;
  const auto errors = f.validate();
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].path, "family.blend_strides");
  EXPECT_EQ(errors[1].path, "family.members[2].speed_mps");
  EXPECT_NE(errors[1].message.find("members by rising speed"), std::string::npos) << errors[1].message;
  EXPECT_EQ(errors[2].path, "family.members[3].gait.duty_fore");
  // A family with gait changes is one mechanism too many.
  rollout::Setup s;
  s.family = family();
  s.changes.push_back({});
  bool named = false;
  for (const auto& e : s.validate()) named |= e.path == "changes";
  EXPECT_TRUE(named);
}

TEST(GaitFamily, SetsOfDifferentShapesSwitchHalfWay) {
  motion::MotionParams a, b;
  b.hip_height_fore_knots = {0.01, 0.02};   // two knots against four
  b.swing_apex_m = a.swing_apex_m + 0.1;
  EXPECT_TRUE(param::blend(a, b, 0.3) == a);
  EXPECT_TRUE(param::blend(a, b, 0.7) == b);
  motion::MotionParams c = a;
  c.swing_apex_m = a.swing_apex_m + 0.1;
  EXPECT_NEAR(param::blend(a, c, 0.3).swing_apex_m, a.swing_apex_m + 0.03, 1e-12);
}

TEST(SpeedSchedule, LinearBetweenKnotsHeldOutside) {
  CommandProfile c;
  c.forward_end_mps = 9.0;   // the ramp's numbers do not count with a schedule
  c.schedule = {{2.0, 0.0}, {12.0, 0.5}, {22.0, 0.1}};
  EXPECT_EQ(c.at(0.0, 0.8).forward_mps, 0.0);
  EXPECT_NEAR(c.at(7.0, 0.8).forward_mps, 0.25, 1e-12);
  EXPECT_NEAR(c.at(17.0, 0.8).forward_mps, 0.3, 1e-12);
  EXPECT_NEAR(c.at(100.0, 0.8).forward_mps, 0.1, 1e-12);
  EXPECT_EQ(c.ramp_end_s(0.8), 22.0);
  // Distance: 0 to 2 s nothing, a triangle-ish trapezoid to 12 s (2.5 m), then to 22 s
  // (3 m), then 0.1 m/s.
  EXPECT_NEAR(c.distance_m(12.0, 0.8), 2.5, 1e-9);
  EXPECT_NEAR(c.distance_m(32.0, 0.8), 2.5 + 3.0 + 1.0, 1e-9);
  EXPECT_NEAR(c.distance_m(7.0, 0.8), 0.5 * 5.0 * 0.25, 1e-9);
  // Without a schedule the ramp, as before.
  CommandProfile r;
  r.forward_end_mps = 0.4;
  r.ramp_strides = 10;
  EXPECT_NEAR(r.at(4.0, 0.8).forward_mps, 0.2, 1e-12);
  EXPECT_NEAR(r.ramp_end_s(0.8), 8.0, 1e-12);
  EXPECT_NEAR(r.distance_m(10.0, 0.8), 8.0 * 0.2 + 2.0 * 0.4, 1e-12);
}

TEST(SpeedSchedule, KnotsOutOfOrderOrTooFastAreNamed) {
  rollout::Setup s;
  s.command.schedule = {{1.0, 0.0}, {1.0, 0.2}, {0.5, 0.1}, {3.0, 4.0}, {NAN, 0.0}};
  std::vector<std::string> paths, messages;
  for (const auto& e : s.validate()) paths.push_back(e.path), messages.push_back(e.message);
  EXPECT_EQ(paths, (std::vector<std::string>{"command.schedule[1]", "command.schedule[2]", "command.schedule[3]",
                                             "command.schedule[4]"}));
  EXPECT_NE(messages[0].find("expected a gait time after 1 s"), std::string::npos) << messages[0];
  EXPECT_NE(messages[2].find("expected a forward speed in [-3, 3]"), std::string::npos) << messages[2];
}
