#include "gait/aps.h"

#include <cmath>

namespace pronk::gait {

std::vector<param::FieldError> ApsParams::validate(std::string_view prefix) const {
  std::vector<param::FieldError> errors;
  param::check_ranges(*this, prefix, errors);
  return errors;
}

double wrap01(double x) {
  double u = x - std::floor(x);
  // x a hair below an integer rounds to exactly 1.0: that is the start of the next cycle.
  return u >= 1.0 ? 0.0 : u;
}

}  // namespace pronk::gait
