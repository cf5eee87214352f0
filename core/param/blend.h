#pragma once
// Linear interpolation of two parameter sets of one type, scalar by scalar through their
// visit() (param/scalar.h): what a gait transition does to the motion and control
// parameters while the gait clock blends the APS pattern. Header-only like scalar.h.
#include <cstddef>
#include <string_view>
#include <vector>

#include "param/scalar.h"

namespace pronk::param {

// a + s (b - a) for every scalar; s = 0 gives a and s = 1 gives b exactly. Both ends are
// valid parameter sets and every range is an interval, so the blend is valid too. Sets of
// different shapes (hip height curves with other numbers of knots) have no scalar-by-
// scalar blend: they switch half way.
template <class P>
P blend(const P& a, const P& b, double s) {
  if (s <= 0.0) return a;
  if (s >= 1.0) return b;
  std::vector<double> to;
  b.visit([&to](std::string_view, const double& v, const Range&) { to.push_back(v); });
  P out = a;
  std::size_t i = 0;
  out.visit([&](std::string_view, double& v, const Range&) {
    if (i < to.size()) v += s * (to[i] - v);
    ++i;
  });
  if (i != to.size()) return s < 0.5 ? a : b;   // not the same shape
  return out;
}

}  // namespace pronk::param
