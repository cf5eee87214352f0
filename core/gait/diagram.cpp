#include "gait/diagram.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "gait/schedule.h"

namespace pronk::gait {

namespace {

struct LegTiming {
  double first_touchdown_s;
  double cycle_s;
  double duty;
};

// When each leg first touches down (t >= 0 after wrapping) and how it repeats.
std::array<LegTiming, kNumLegs> leg_timings(const ApsParams& a) {
  const double lh = a.lag_pair * a.cycle_fore_s;
  return {{{0.0, a.cycle_fore_s, a.duty_fore},
           {a.lag_fore * a.cycle_fore_s, a.cycle_fore_s, a.duty_fore},
           {lh, a.cycle_hind_s, a.duty_hind},
           {lh + a.lag_hind * a.cycle_hind_s, a.cycle_hind_s, a.duty_hind}}};
}

}  // namespace

std::array<std::vector<Interval>, kNumLegs> stance_intervals(const ApsParams& a) {
  std::array<std::vector<Interval>, kNumLegs> out;
  const auto timing = leg_timings(a);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double start = wrap01(timing[leg].first_touchdown_s / timing[leg].cycle_s);
    const double end = start + timing[leg].duty;
    if (end <= 1.0) {
      out[leg].push_back({start, end});
    } else {
      out[leg].push_back({0.0, end - 1.0});
      out[leg].push_back({start, 1.0});
    }
  }
  return out;
}

std::vector<StanceSegment> stance_profile(const ApsParams& a, double t0, double t1) {
  std::vector<StanceSegment> out;
  if (!(t1 > t0)) return out;
  const auto timing = leg_timings(a);
  std::vector<double> events{t0};
  std::size_t expected = 2;
  for (const auto& lt : timing) expected += 2 * static_cast<std::size_t>((t1 - t0) / lt.cycle_s + 3);
  events.reserve(std::min<std::size_t>(expected, std::size_t{1} << 22));
  for (const auto& lt : timing) {
    // Touch-downs at first + k D, lift-offs DF D later, for every k reaching into [t0, t1]:
    // one leg's events come in time order, so merging the legs' runs replaces a sort of
    // up to ~500000 events (D_f = 60 s against D_h = 0.05 s).
    const std::size_t run = events.size();
    const auto k0 = static_cast<long long>(std::floor((t0 - lt.first_touchdown_s) / lt.cycle_s)) - 1;
    for (long long k = k0;; ++k) {
      const double td = lt.first_touchdown_s + static_cast<double>(k) * lt.cycle_s;
      if (td > t1) break;
      for (double e : {td, td + lt.duty * lt.cycle_s})
        if (e > t0 && e < t1) events.push_back(e);
    }
    std::inplace_merge(events.begin(), events.begin() + static_cast<std::ptrdiff_t>(run), events.end());
  }
  events.push_back(t1);
  // Rounding can put a lift-off (duty 1) a hair past the next touch-down.
  if (!std::is_sorted(events.begin(), events.end())) std::sort(events.begin(), events.end());
  const double merge = 1e-9 * std::min(a.cycle_fore_s, a.cycle_hind_s);
  std::vector<double> cuts;
  cuts.reserve(events.size());
  for (double e : events) {
    if (cuts.empty() || e - cuts.back() > merge) cuts.push_back(e);
  }
  cuts.back() = t1;  // a merged last event must not cut the window short
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    // The mask only, not schedule_at()'s whole state: with D_f = 60 s against D_h = 0.05 s
    // there are ~500000 cuts in 100 fore cycles (pronk gait took ~1 s in a sanitizer build).
    const unsigned mask = stance_mask_at(a, 0.5 * (cuts[i] + cuts[i + 1]));
    StanceSegment s{cuts[i], cuts[i + 1], mask, std::popcount(mask)};
    if (!out.empty() && out.back().mask == s.mask)
      out.back().end_s = s.end_s;
    else
      out.push_back(s);
  }
  return out;
}

GaitFigures gait_figures(const ApsParams& a) {
  GaitFigures f;
  const int cycles = a.steady() ? 1 : 100;
  f.window_s = cycles * a.cycle_fore_s;
  const auto profile = stance_profile(a, 0.0, f.window_s);
  f.min_legs_in_stance = kNumLegs;
  f.max_legs_in_stance = 0;
  double flight = 0.0;
  int flights = 0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto& s = profile[i];
    f.min_legs_in_stance = std::min(f.min_legs_in_stance, s.count);
    f.max_legs_in_stance = std::max(f.max_legs_in_stance, s.count);
    if (s.count == 0) {
      flight += s.end_s - s.start_s;
      ++flights;  // segments alternate masks, so each flight segment is its own phase
    }
  }
  // A flight phase running over the end of the steady cycle into its start is one phase.
  if (a.steady() && profile.size() > 1 && profile.front().count == 0 && profile.back().count == 0) --flights;
  f.flight_fraction = flight / f.window_s;
  f.flight_phases_per_cycle = static_cast<double>(flights) / cycles;
  return f;
}

}  // namespace pronk::gait
