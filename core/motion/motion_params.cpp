#include "motion/motion_params.h"

namespace pronk::motion {

std::vector<param::FieldError> MotionParams::validate(std::string_view prefix) const {
  std::vector<param::FieldError> errors;
  const std::string p(prefix);
  for (const auto* knots : {&hip_height_fore_knots, &hip_height_hind_knots}) {
    const char* key = knots == &hip_height_fore_knots ? "hip_height_fore_knots" : "hip_height_hind_knots";
    if (knots->empty() || knots->size() > static_cast<std::size_t>(kMaxKnots))
      errors.push_back({p + key, p + key + " has " + std::to_string(knots->size()) + " knots, expected 1 to " +
                                     std::to_string(kMaxKnots)});
  }
  param::check_ranges(*this, prefix, errors);
  if (swing_lateral_start < swing_lateral_end) return errors;
  if (param::closed_open(0.0, 1.0).contains(swing_lateral_start) && param::open_closed(0.0, 1.0).contains(swing_lateral_end))
    errors.push_back({p + "swing_lateral_end", p + "swing_lateral_end is " + param::Range::format(swing_lateral_end) +
                                                   ", expected a value above swing_lateral_start (" +
                                                   param::Range::format(swing_lateral_start) + ")"});
  return errors;
}

}  // namespace pronk::motion
