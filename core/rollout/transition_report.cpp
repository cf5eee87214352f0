#include "rollout/transition_report.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gait/transition.h"

namespace pronk::rollout {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The touch-down of `times` nearest to `expected`, within half a cycle of it; NaN if none.
double nearest(const std::vector<double>& times, double expected, double cycle_s) {
  double best = kNaN, best_d = 0.5 * cycle_s;
  for (double t : times) {
    const double d = std::abs(t - expected);
    if (d < best_d) best_d = d, best = t;
  }
  return best;
}

}  // namespace

std::vector<StrideLags> stride_lags(const std::array<LegFootfalls, 4>& legs, const gait::ApsParams& planned,
                                    double from_s, double to_s) {
  std::vector<StrideLags> out;
  // LF's touch-downs that open a stride: a foot that bounces or re-touches within half a
  // planned cycle opens none.
  std::vector<double> lf;
  for (double t : legs[0].touchdowns_s)
    if (lf.empty() || t - lf.back() >= 0.5 * planned.cycle_fore_s) lf.push_back(t);
  const auto& lh = legs[2].touchdowns_s;
  const std::array<double, 3> plan = {planned.lag_fore, gait::wrap01(planned.lag_pair), planned.lag_hind};
  for (std::size_t k = 0; k + 1 < lf.size(); ++k) {
    const double t0 = lf[k], cycle = lf[k + 1] - lf[k];
    if (t0 < from_s || lf[k + 1] > to_s || !(cycle > 0)) continue;   // whole strides only
    StrideLags s;
    s.start_s = t0;
    const double rf = nearest(legs[1].touchdowns_s, t0 + plan[0] * cycle, cycle);
    const double lh_t = nearest(lh, t0 + plan[1] * cycle, cycle);
    s.lags[0] = gait::wrap01((rf - t0) / cycle);
    s.lags[1] = gait::wrap01((lh_t - t0) / cycle);
    s.lags[2] = kNaN;
    if (!std::isnan(lh_t)) {
      // RH against LH, in LH's own interval (the hind cycle).
      const auto next = std::upper_bound(lh.begin(), lh.end(), lh_t);
      const double hind_cycle = next != lh.end() ? *next - lh_t : cycle;
      const double rh = nearest(legs[3].touchdowns_s, lh_t + plan[2] * hind_cycle, hind_cycle);
      s.lags[2] = gait::wrap01((rh - lh_t) / hind_cycle);
    }
    for (int i = 0; i < 3; ++i)
      s.worst_error = std::isnan(s.lags[i]) ? std::numeric_limits<double>::infinity()
                                            : std::max(s.worst_error, std::abs(gait::lag_difference(plan[i], s.lags[i])));
    out.push_back(s);
  }
  return out;
}

std::vector<TransitionReport> transition_reports(const Setup& setup, const RolloutMetrics& metrics) {
  std::vector<TransitionReport> out;
  for (std::size_t i = 0; i < setup.changes.size(); ++i) {
    const GaitChange& c = setup.changes[i];
    TransitionReport r;
    r.to = c.name;
    r.at_s = c.at_s;
    r.strides = c.strides;
    r.rephase = c.rephase;
    r.planned = {c.gait.lag_fore, gait::wrap01(c.gait.lag_pair), c.gait.lag_hind};
    const double end = i + 1 < setup.changes.size() ? setup.changes[i + 1].at_s : metrics.seconds;
    r.strides_after = stride_lags(metrics.legs, c.gait, c.at_s, end);
    // Settled from the first stride after which no stride leaves the tolerance.
    for (int k = static_cast<int>(r.strides_after.size()); k > 0; --k) {
      if (r.strides_after[k - 1].worst_error > kLagTolerance) break;
      r.settled_stride = k;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace pronk::rollout
