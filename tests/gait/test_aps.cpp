// APS parameters: validation messages per field, and the visit() list the preset loader,
// GUI and optimizer share.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "gait/aps.h"

using pronk::gait::ApsParams;

namespace {

// The single error of `a`, which must have exactly one.
std::string only_error(const ApsParams& a, const std::string& path) {
  const auto errors = a.validate();
  EXPECT_EQ(errors.size(), 1u);
  if (errors.size() != 1u) return {};
  EXPECT_EQ(errors[0].path, path);
  return errors[0].message;
}

}  // namespace

TEST(ApsValidate, DefaultsAreValid) { EXPECT_TRUE(ApsParams{}.validate().empty()); }

TEST(ApsValidate, DurationsMustBePositive) {
  ApsParams a;
  a.cycle_fore_s = 0.0;
  EXPECT_EQ(only_error(a, "gait.cycle_fore_s"), "gait.cycle_fore_s is 0, expected a value in [0.05, 60]");
  a = {};
  a.cycle_hind_s = -0.5;
  EXPECT_EQ(only_error(a, "gait.cycle_hind_s"), "gait.cycle_hind_s is -0.5, expected a value in [0.05, 60]");
}

TEST(ApsValidate, DutyFactorsAreInZeroToOneAndOneMeansStanding) {
  for (double bad : {0.0, -0.1, 1.5, 1.0000001}) {
    ApsParams a;
    a.duty_fore = bad;
    EXPECT_NE(only_error(a, "gait.duty_fore").find("expected a value in (0, 1]"), std::string::npos);
    a = {};
    a.duty_hind = bad;
    EXPECT_NE(only_error(a, "gait.duty_hind").find("(0, 1]"), std::string::npos);
  }
  ApsParams stand;
  stand.duty_fore = stand.duty_hind = 1.0;
  EXPECT_TRUE(stand.validate().empty());
}

TEST(ApsValidate, LagsAreClosedUnitIntervalSoAPaceIsAccepted) {
  ApsParams a;
  a.lag_pair = 1.0;  // the pace's PL = 100 %
  a.lag_fore = 0.0;
  a.lag_hind = 1.0;
  EXPECT_TRUE(a.validate().empty());
  a.lag_fore = 1.01;
  EXPECT_EQ(only_error(a, "gait.lag_fore"), "gait.lag_fore is 1.01, expected a value in [0, 1]");
  a = {};
  a.lag_hind = -0.01;
  EXPECT_EQ(only_error(a, "gait.lag_hind"), "gait.lag_hind is -0.01, expected a value in [0, 1]");
}

TEST(ApsValidate, EveryBadFieldIsReportedAndNanIsBad) {
  ApsParams a;
  a.cycle_fore_s = std::numeric_limits<double>::quiet_NaN();
  a.duty_hind = 2.0;
  a.lag_pair = std::numeric_limits<double>::infinity();
  const auto errors = a.validate("x.");
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].path, "x.cycle_fore_s");
  EXPECT_EQ(errors[1].path, "x.duty_hind");
  EXPECT_EQ(errors[2].path, "x.lag_pair");
}

TEST(ApsVisit, NamesEveryScalarOnceWithTypicalInsideValid) {
  ApsParams a;
  std::set<std::string> names;
  int n = 0;
  a.visit([&](std::string_view name, double& v, const pronk::param::Range& r) {
    names.insert(std::string(name));
    ++n;
    EXPECT_TRUE(r.contains(v)) << name;
    EXPECT_TRUE(r.contains(r.typical_lower)) << name;
    EXPECT_TRUE(r.contains(r.typical_upper)) << name;
    EXPECT_LT(r.typical_lower, r.typical_upper) << name;
  });
  EXPECT_EQ(n, 7);
  EXPECT_EQ(names, (std::set<std::string>{"cycle_fore_s", "cycle_hind_s", "duty_fore", "duty_hind", "lag_fore",
                                          "lag_pair", "lag_hind"}));
  // Writing through the visitor changes the struct: the optimizer relies on it.
  a.visit([](std::string_view name, double& v, const pronk::param::Range&) {
    if (name == "duty_hind") v = 0.3;
  });
  EXPECT_EQ(a.duty_hind, 0.3);
}
