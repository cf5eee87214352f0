#include "rollout/gait_family.h"

#include <algorithm>
#include <cmath>

#include "param/blend.h"
#include "rollout/command_ranges.h"

namespace pronk::rollout {

namespace {

FamilyPick at_member(const FamilyMember& m, double position) {
  return {position, m.name, m.gait, m.motion, m.control};
}

gait::GaitClass class_of(const FamilyMember& m) { return gait::classify(m.gait); }

}  // namespace

double GaitFamily::position(double v, std::optional<double> current) const {
  if (members.empty()) return 0.0;
  const std::size_t n = members.size();
  if (!(v > members.front().speed_mps)) return 0.0;
  if (v >= members.back().speed_mps) return static_cast<double>(n - 1);
  std::size_t i = 0;
  while (members[i + 1].speed_mps <= v) ++i;   // members[i].speed <= v < members[i + 1].speed
  const FamilyMember &a = members[i], &b = members[i + 1];
  const double gap = b.speed_mps - a.speed_mps;
  if (class_of(a) == class_of(b)) return static_cast<double>(i) + (v - a.speed_mps) / gap;
  // Different classes: the faster gait from past the middle, by the hysteresis band in the
  // direction the speed moves (from the member the robot runs now).
  const double middle = a.speed_mps + 0.5 * gap, band = hysteresis * gap;
  double switch_at = middle;
  if (current && *current <= static_cast<double>(i) + 1e-9) switch_at = middle + band;
  if (current && *current >= static_cast<double>(i + 1) - 1e-9) switch_at = middle - band;
  return static_cast<double>(v >= switch_at ? i + 1 : i);
}

FamilyPick GaitFamily::at(double position) const {
  if (members.empty()) return {};
  const double last = static_cast<double>(members.size() - 1);
  const double x = std::clamp(position, 0.0, last);
  const std::size_t i = static_cast<std::size_t>(std::floor(x));
  const double s = x - static_cast<double>(i);
  if (i + 1 >= members.size() || s <= 0.0) return at_member(members[std::min(i, members.size() - 1)], x);
  const FamilyMember &a = members[i], &b = members[i + 1];
  return {x, s < 0.5 ? a.name : b.name, param::blend(a.gait, b.gait, s), param::blend(a.motion, b.motion, s),
          param::blend(a.control, b.control, s)};
}

std::vector<param::FieldError> GaitFamily::validate() const {
  std::vector<param::FieldError> errors;
  if (!(blend_strides >= 0.0 && blend_strides <= kMaxTransitionStrides))
    errors.push_back({"family.blend_strides", "family.blend_strides is " + param::Range::format(blend_strides) +
                                                  ", expected a number of strides in [0, " +
                                                  param::Range::format(kMaxTransitionStrides) + "]"});
  if (!(hysteresis >= 0.0 && hysteresis <= 0.5))
    errors.push_back({"family.hysteresis", "family.hysteresis is " + param::Range::format(hysteresis) +
                                               ", expected a share of the speed gap in [0, 0.5]"});
  for (std::size_t i = 0; i < members.size(); ++i) {
    const FamilyMember& m = members[i];
    const std::string at = "family.members[" + std::to_string(i) + "]";
    if (!(std::abs(m.speed_mps) <= kMaxForwardSpeedMps))
      errors.push_back({at + ".speed_mps", at + ".speed_mps is " + param::Range::format(m.speed_mps) +
                                               ", expected a forward speed in [" + param::Range::format(-kMaxForwardSpeedMps) +
                                               ", " + param::Range::format(kMaxForwardSpeedMps) + "]"});
    else if (i > 0 && !(m.speed_mps > members[i - 1].speed_mps))
      errors.push_back({at + ".speed_mps", at + ".speed_mps is " + param::Range::format(m.speed_mps) +
                                               ", expected more than the member before (" +
                                               param::Range::format(members[i - 1].speed_mps) + "): members by rising speed"});
    for (auto& e : m.gait.validate(at + ".gait.")) errors.push_back(e);
    for (auto& e : m.motion.validate(at + ".motion.")) errors.push_back(e);
    for (auto& e : m.control.validate(at + ".control.")) errors.push_back(e);
  }
  return errors;
}

}  // namespace pronk::rollout
