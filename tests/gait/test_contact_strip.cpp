// The measured contact strip of the gait diagram: it keeps just under one cycle of each
// leg's row, and its newest sample is the latest measurement.
#include <gtest/gtest.h>

#include "gait/contact_strip.h"
#include "gait/schedule.h"

namespace pronk::gait {
namespace {

TEST(ContactStrip, KeepsLessThanOneCycleAndWraps) {
  ApsParams aps;
  ContactStrip strip;
  for (double t = 0; t < 3 * aps.cycle_fore_s; t += 0.01) {
    const auto g = schedule_at(aps, t);
    strip.add(aps, g, {true, false, true, false});
  }
  for (int leg = 0; leg < 4; ++leg) {
    double covered = 0;
    for (const auto& s : strip.samples(leg)) covered += s.advance;
    EXPECT_LT(covered, 1.0);
    EXPECT_GT(covered, 0.95);
    EXPECT_EQ(strip.samples(leg).back().contact, leg % 2 == 0);
  }
}

}  // namespace
}  // namespace pronk::gait
