#include "rollout/gait_classes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pronk::rollout {

namespace {

struct Stance {
  double from = 0.0, to = 0.0;
};

// A leg's stances as intervals: each touch-down to the next lift-off after it (the last
// stance may still be open; a stance going on when the recording began has no touch-down
// and is left out).
std::vector<Stance> stances(const LegFootfalls& f) {
  std::vector<Stance> out;
  for (double td : f.touchdowns_s) {
    const auto lo = std::upper_bound(f.liftoffs_s.begin(), f.liftoffs_s.end(), td);
    out.push_back({td, lo != f.liftoffs_s.end() ? *lo : std::numeric_limits<double>::infinity()});
  }
  return out;
}

double overlap(const std::vector<Stance>& s, double t0, double t1) {
  double sum = 0.0;
  for (const Stance& x : s) sum += std::max(0.0, std::min(x.to, t1) - std::max(x.from, t0));
  return sum;
}

// The first touch-down from a little before `t0` on, within one cycle `T` of it; NaN if
// none. Feet that land together land a few milliseconds apart either way, so a window
// starting exactly at t0 would miss a foot landing just before LF in one stride and just
// after its next touch-down in the next.
double first_from(const std::vector<double>& times, double t0, double T) {
  constexpr double kEarly = 0.05;   // of a cycle
  const auto it = std::lower_bound(times.begin(), times.end(), t0 - kEarly * T);
  return it != times.end() && *it < t0 + (1.0 - kEarly) * T ? *it : std::numeric_limits<double>::quiet_NaN();
}

// Time in [t0, t1) with no leg in stance.
double flight_time(const std::array<std::vector<Stance>, 4>& legs, double t0, double t1) {
  std::vector<Stance> all;
  for (const auto& l : legs)
    for (const Stance& s : l)
      if (s.to > t0 && s.from < t1) all.push_back({std::max(s.from, t0), std::min(s.to, t1)});
  std::sort(all.begin(), all.end(), [](const Stance& a, const Stance& b) { return a.from < b.from; });
  double covered_to = t0, flight = 0.0;
  for (const Stance& s : all) {
    if (s.from > covered_to) flight += s.from - covered_to;
    covered_to = std::max(covered_to, s.to);
  }
  return flight + std::max(0.0, t1 - covered_to);
}

}  // namespace

std::vector<MeasuredStride> measured_strides(const std::array<LegFootfalls, 4>& legs, double from_s, double to_s) {
  std::array<std::vector<Stance>, 4> st;
  for (int i = 0; i < 4; ++i) st[i] = stances(legs[i]);
  std::vector<double> lf;
  for (double t : legs[0].touchdowns_s)
    if (lf.empty() || t - lf.back() >= kMinStrideS) lf.push_back(t);
  std::vector<MeasuredStride> out;
  for (std::size_t k = 0; k + 1 < lf.size(); ++k) {
    const double t0 = lf[k], t1 = lf[k + 1], T = t1 - t0;
    if (t0 < from_s || t1 > to_s) continue;
    MeasuredStride m;
    m.start_s = t0;
    m.aps.cycle_fore_s = m.aps.cycle_hind_s = T;
    m.aps.duty_fore = 0.5 * (overlap(st[0], t0, t1) + overlap(st[1], t0, t1)) / T;
    m.aps.duty_hind = 0.5 * (overlap(st[2], t0, t1) + overlap(st[3], t0, t1)) / T;
    const double rf = first_from(legs[1].touchdowns_s, t0, T);
    const double lh = first_from(legs[2].touchdowns_s, t0, T);
    const double rh = std::isnan(lh) ? lh : first_from(legs[3].touchdowns_s, lh, T);
    m.complete = !std::isnan(rf) && !std::isnan(lh) && !std::isnan(rh);
    if (m.complete) {
      m.aps.lag_fore = gait::wrap01((rf - t0) / T);
      m.aps.lag_pair = gait::wrap01((lh - t0) / T);
      m.aps.lag_hind = gait::wrap01((rh - lh) / T);
    }
    m.flight_fraction = flight_time(st, t0, t1) / T;
    m.gait_class = classify_measured(m.aps, m.flight_fraction, m.complete);
    out.push_back(m);
  }
  return out;
}

gait::GaitClass classify_measured(const gait::ApsParams& aps, double flight_fraction, bool complete) {
  if (!complete) return gait::GaitClass::Other;
  // Duty factors as measured may read a hair below what classify() needs for a static
  // walk or above a flight's; the flight decides the trot's kind, as measured.
  const gait::GaitClass c = gait::classify(aps, kMeasuredLagTolerance);
  if (c == gait::GaitClass::Trot || c == gait::GaitClass::FlyingTrot)
    return flight_fraction >= kMinMeasuredFlight ? gait::GaitClass::FlyingTrot : gait::GaitClass::Trot;
  return c;
}

std::vector<std::string> gait_classes_seen(const RolloutMetrics& metrics, int min_strides, double min_seconds) {
  const std::vector<MeasuredStride> strides =
      measured_strides(metrics.legs, 0.0, std::numeric_limits<double>::infinity());
  std::vector<std::string> out;
  std::size_t run_start = 0;
  for (std::size_t k = 0; k <= strides.size(); ++k) {
    if (k < strides.size() && strides[k].gait_class == strides[run_start].gait_class) continue;
    if (k == run_start) continue;   // no strides at all
    const MeasuredStride& last = strides[k - 1];
    const double held_s = last.start_s + last.aps.cycle_fore_s - strides[run_start].start_s;
    const bool other = strides[run_start].gait_class == gait::GaitClass::Other;
    if (static_cast<int>(k - run_start) >= min_strides || (!other && held_s >= min_seconds)) {
      const std::string name(gait::class_name(strides[run_start].gait_class));
      if (out.empty() || out.back() != name) out.push_back(name);
    }
    run_start = k;
  }
  return out;
}

}  // namespace pronk::rollout
