// The transition report on synthetic footfalls: a stride on the diagram has no error, a
// leg that did not step makes the stride fail, a bouncing LF opens no extra stride, and
// the settled stride is the first after which every stride stays on the diagram. And the
// setup's gait changes are validated.
#include <gtest/gtest.h>

#include <cmath>

#include "gait/patterns.h"
#include "rollout/transition_report.h"

using namespace pronk;
using namespace pronk::rollout;

namespace {

// Footfalls of `aps` with touch-downs exactly on the diagram over [t0, t1), each leg's
// touch-down moved by `late[leg]` cycles.
std::array<LegFootfalls, 4> footfalls(const gait::ApsParams& aps, double t0, double t1,
                                      std::array<double, 4> late = {}) {
  std::array<LegFootfalls, 4> legs;
  const double D = aps.cycle_fore_s;
  const std::array<double, 4> lag = {0.0, aps.lag_fore, aps.lag_pair, aps.lag_pair + aps.lag_hind};
  for (double t = t0; t < t1; t += D)
    for (int leg = 0; leg < 4; ++leg) legs[leg].touchdowns_s.push_back(t + (lag[leg] + late[leg]) * D);
  return legs;
}

}  // namespace

TEST(TransitionReport, StridesOnTheDiagramHaveNoError) {
  const gait::ApsParams trot = gait::find_pattern("trot")->aps;
  const auto legs = footfalls(trot, 1.0, 9.0);
  const auto strides = stride_lags(legs, trot, 0.0, 20.0);
  ASSERT_GE(strides.size(), 8u);
  for (const auto& s : strides) {
    EXPECT_NEAR(s.lags[0], 0.5, 1e-9);
    EXPECT_NEAR(s.lags[1], 0.5, 1e-9);
    EXPECT_NEAR(s.lags[2], 0.5, 1e-9);
    EXPECT_LT(s.worst_error, 1e-9);
  }
}

TEST(TransitionReport, ErrorIsTheLargestLagOffsetTakenRoundTheCycle) {
  gait::ApsParams pace = gait::find_pattern("pace")->aps;   // PL 1: LH with LF
  const auto legs = footfalls(pace, 0.0, 8.0, {0.0, 0.0, -0.03, 0.08});
  const auto strides = stride_lags(legs, pace, 0.5, 20.0);
  ASSERT_FALSE(strides.empty());
  for (const auto& s : strides) {
    EXPECT_NEAR(s.lags[1], 0.97, 1e-9);        // LH 0.03 early: 0.97, not -0.03
    EXPECT_NEAR(s.worst_error, 0.11, 1e-9);    // RH is 0.08 late against LH, which is 0.03 early
  }
}

TEST(TransitionReport, AMissingLegFailsTheStrideAndABounceOpensNone) {
  const gait::ApsParams trot = gait::find_pattern("trot")->aps;
  auto legs = footfalls(trot, 0.0, 8.0);
  legs[1].touchdowns_s.erase(legs[1].touchdowns_s.begin() + 3);   // RF skips a step
  legs[0].touchdowns_s.insert(legs[0].touchdowns_s.begin() + 5, legs[0].touchdowns_s[4] + 0.04);   // LF bounces
  const auto strides = stride_lags(legs, trot, 0.0, 20.0);
  int failed = 0;
  for (const auto& s : strides) {
    if (std::isinf(s.worst_error)) {
      ++failed;
      EXPECT_TRUE(std::isnan(s.lags[0]));
    }
  }
  EXPECT_EQ(failed, 1);
  for (std::size_t k = 1; k < strides.size(); ++k)   // one stride per cycle, the bounce merged
    EXPECT_NEAR(strides[k].start_s - strides[k - 1].start_s, trot.cycle_fore_s, 1e-9);
}

TEST(TransitionReport, SettledIsTheFirstStrideThatStaysOnTheDiagram) {
  // A trot whose RF arrives 0.2, 0.1, 0.07, 0.0, 0.06 (one slip back out), then 0 late.
  const gait::ApsParams trot = gait::find_pattern("trot")->aps;
  auto legs = footfalls(trot, 0.0, 12.0);
  const double late[] = {0.2, 0.1, 0.07, 0.0, 0.06};
  for (int k = 0; k < 5; ++k) legs[1].touchdowns_s[k] += late[k] * trot.cycle_fore_s;
  rollout::Setup setup;
  GaitChange change;
  change.at_s = 0.0;
  change.gait = trot;
  change.name = "trot";
  setup.changes = {change};
  RolloutMetrics m;
  m.legs = legs;
  m.seconds = 12.0;
  const auto reports = transition_reports(setup, m);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].to, "trot");
  EXPECT_EQ(reports[0].settled_stride, 6);   // stride 5 leaves the tolerance again
  // Strides that run into the next change belong to neither.
  GaitChange later = change;
  later.at_s = 4.0;
  setup.changes.push_back(later);
  const auto two = transition_reports(setup, m);
  ASSERT_EQ(two.size(), 2u);
  for (const auto& s : two[0].strides_after) EXPECT_LE(s.start_s + trot.cycle_fore_s, 4.0 + 1e-9);
  EXPECT_EQ(two[1].settled_stride, 1);
}

TEST(GaitChanges, SetupValidationNamesTheBadChange) {
  rollout::Setup setup;
  GaitChange a, b;
  a.at_s = 5.0;
  b.at_s = 3.0;                 // before a
  b.strides = 500.0;            // too many
  b.gait.duty_fore = 1.5;       // invalid pattern
  setup.changes = {a, b};
  const auto errors = setup.validate();
  auto has = [&](const std::string& path) {
    for (const auto& e : errors)
      if (e.path == path) return true;
    return false;
  };
  EXPECT_TRUE(has("changes[1].at_s"));
  EXPECT_TRUE(has("changes[1].strides"));
  EXPECT_TRUE(has("changes[1].gait.duty_fore"));
  EXPECT_FALSE(has("changes[0].at_s"));
  setup.changes = {a};
  EXPECT_TRUE(setup.validate().empty());
}
