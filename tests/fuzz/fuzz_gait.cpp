// libFuzzer target: `pronk gait`'s APS maths on arbitrary numbers. The input's first byte
// picks how the next bytes become the seven APS numbers: as raw doubles (any bit pattern:
// NaN, infinities, subnormals, 1e308), or as fractions of each parameter's valid range
// (ends included) so the valid set is searched densely. Invalid numbers must be refused by
// validate() (and GaitClock must throw std::invalid_argument); valid ones must give
// stance bars within the cycle, figures in range, a class, and a running clock, quickly.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "fuzz_check.h"
#include "gait/classify.h"
#include "gait/diagram.h"
#include "gait/schedule.h"

namespace {

using namespace pronk;

gait::ApsParams from_bytes(const std::uint8_t* data, std::size_t size) {
  gait::ApsParams a;
  const bool raw = size > 0 && (data[0] & 1) == 0;
  const std::uint8_t* p = data + (size > 0 ? 1 : 0);
  std::size_t left = size > 0 ? size - 1 : 0;
  int k = 0;
  a.visit([&](std::string_view, double& v, const param::Range& r) {
    if (raw) {
      if (left < sizeof(double)) return;
      std::memcpy(&v, p, sizeof(double));
      p += sizeof(double);
      left -= sizeof(double);
    } else {
      if (left < 2) return;
      const double u = (p[0] | (p[1] << 8)) / 65535.0;   // [0, 1], ends included
      p += 2;
      left -= 2;
      v = r.lower + u * (r.upper - r.lower);
    }
    ++k;
  });
  return a;
}

void check_valid(const gait::ApsParams& a) {
  const auto bars = gait::stance_intervals(a);
  for (const auto& leg : bars) {
    fuzz::check(!leg.empty() && leg.size() <= 2, "a leg has no stance bar or more than two");
    for (const auto& iv : leg)
      fuzz::check(iv.start >= 0.0 && iv.end <= 1.0 && iv.start <= iv.end, "a stance bar outside [0, 1]");
  }
  const gait::GaitFigures f = gait::gait_figures(a);
  fuzz::check(f.flight_fraction >= 0.0 && f.flight_fraction <= 1.0 + 1e-12, "flight fraction outside [0, 1]");
  fuzz::check(f.min_legs_in_stance >= 0 && f.min_legs_in_stance <= f.max_legs_in_stance && f.max_legs_in_stance <= 4,
              "legs in stance outside 0..4");
  fuzz::check(std::isfinite(f.flight_phases_per_cycle) && f.flight_phases_per_cycle >= 0, "flight phases per cycle");
  const gait::GaitClass c = gait::classify(a);
  fuzz::check(!gait::class_name(c).empty() && !gait::class_label(c).empty(), "a class without a name");
  (void)gait::is_symmetrical(a);
  gait::GaitClock clock(a);
  for (int i = 0; i < 50; ++i) {
    clock.advance(0.0137 * a.cycle_fore_s);
    const gait::GaitState s = clock.state();
    for (const auto& leg : s.legs) {
      fuzz::check(leg.phase >= 0.0 && leg.phase < 1.0, "leg phase outside [0, 1)");
      fuzz::check(leg.cycle_phase >= 0.0 && leg.cycle_phase < 1.0, "cycle phase outside [0, 1)");
      fuzz::check(leg.next_touchdown_s > s.time_s - 1e-9 && std::isfinite(leg.next_liftoff_s), "next touch-down in the past");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const gait::ApsParams a = from_bytes(data, size);
  const auto errors = a.validate();
  for (const auto& e : errors) fuzz::check_message("gait: " + e.message, "gait");
  if (errors.empty()) {
    check_valid(a);
    return 0;
  }
  try {
    gait::GaitClock clock(a);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  fuzz::fail("GaitClock accepted numbers validate() refuses");
}
