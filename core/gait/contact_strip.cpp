#include "gait/contact_strip.h"

namespace pronk::gait {

double diagram_position(const ApsParams& aps, const GaitState& g, int leg) {
  if (is_fore(leg)) return wrap01(g.fore_phase);
  // LH touches down PL * D_f after LF, which is where its bar starts on the hind axis.
  return wrap01(g.hind_phase + aps.lag_pair * aps.cycle_fore_s / aps.cycle_hind_s);
}

void ContactStrip::add(const ApsParams& aps, const GaitState& g, const std::array<bool, kNumLegs>& contact) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    auto& s = samples_[leg];
    const double pos = diagram_position(aps, g, leg);
    const double advance = s.empty() ? 0.0 : wrap01(pos - s.back().position);
    s.push_back({pos, advance, contact[leg]});
    covered_[leg] += advance;
    // Keep just under one cycle so the oldest measurements never overdraw the newest.
    while (s.size() > 1 && covered_[leg] > 0.985) {
      s.pop_front();
      covered_[leg] -= s.front().advance;
      s.front().advance = 0.0;
    }
  }
}

ContactStrip ContactStrip::from_samples(std::array<std::deque<Sample>, kNumLegs> rows) {
  ContactStrip strip;
  strip.samples_ = std::move(rows);
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const Sample& s : strip.samples_[leg]) strip.covered_[leg] += s.advance;
  return strip;
}

void ContactStrip::clear() {
  for (auto& s : samples_) s.clear();
  covered_.fill(0.0);
}

}  // namespace pronk::gait
