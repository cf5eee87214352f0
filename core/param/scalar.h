#pragma once
// How a tunable scalar is described, shared by every parameter struct (gait, motion, and
// the later control and command sections) so that the preset loader, the GUI sliders and
// the optimizer's ParamSpace read one list of names and bounds instead of three.
//
// The protocol: a parameter struct offers
//   template <class F> void visit(F&& f);          // f(std::string_view name, double& v, const Range& r)
//   template <class F> void visit(F&& f) const;    // f(std::string_view name, const double& v, const Range& r)
// visiting every scalar once, in a fixed order. The name is the scalar's JSON path inside
// its preset section ("duty_fore", "hip_height_fore_knots[2]"); the owner of the section
// prefixes it ("gait.duty_fore"). Header-only and free of any module so that every core
// module can use it without a link dependency.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace pronk::param {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// The valid set of a scalar (with open or closed ends; infinite ends are unbounded) and a
// finite typical interval inside it, for slider ends and the default optimization box.
struct Range {
  double lower = -kInf;
  double upper = kInf;
  bool lower_open = false;
  bool upper_open = false;
  double typical_lower = 0.0;
  double typical_upper = 1.0;

  // False for NaN and infinities as well as for values outside the valid set.
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lower_open ? !(v > lower) : !(v >= lower)) return false;
    if (upper_open ? !(v < upper) : !(v <= upper)) return false;
    return true;
  }

  // "(0, 1)", "[0, 1]", "> 0", "<= 2": the words an error message uses.
  std::string to_string() const {
    const bool lo = std::isfinite(lower), hi = std::isfinite(upper);
    if (lo && hi)
      return std::string(lower_open ? "(" : "[") + format(lower) + ", " + format(upper) + (upper_open ? ")" : "]");
    if (lo) return std::string(lower_open ? "> " : ">= ") + format(lower);
    if (hi) return std::string(upper_open ? "< " : "<= ") + format(upper);
    return "any finite number";
  }

  static std::string format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
  }
};

// The visit() pair of a parameter struct: both forward to the struct's static
// visit_impl(self, f), written once for the const and the non-const case. A struct opts
// in by deriving from Visitable<itself> and defining that visit_impl.
template <class Derived>
struct Visitable {
  template <class F>
  void visit(F&& f) {
    Derived::visit_impl(static_cast<Derived&>(*this), f);
  }
  template <class F>
  void visit(F&& f) const {
    Derived::visit_impl(static_cast<const Derived&>(*this), f);
  }
  bool operator==(const Visitable&) const = default;
};

// [lo, hi], (lo, hi), (lo, hi] ... with the typical interval defaulting to the valid one.
inline Range closed(double lo, double hi) { return {lo, hi, false, false, lo, hi}; }
inline Range open(double lo, double hi) { return {lo, hi, true, true, lo, hi}; }
inline Range open_closed(double lo, double hi) { return {lo, hi, true, false, lo, hi}; }
inline Range closed_open(double lo, double hi) { return {lo, hi, false, true, lo, hi}; }
inline Range positive(double typical_lo, double typical_hi) {
  return {0.0, kInf, true, false, typical_lo, typical_hi};
}
inline Range with_typical(Range r, double lo, double hi) {
  r.typical_lower = lo;
  r.typical_upper = hi;
  return r;
}

// One bad field: its path ("gait.duty_fore") and a sentence saying what is wrong and what
// was expected. Validation returns all of them, not just the first.
struct FieldError {
  std::string path;
  std::string message;
};

// The standard sentence for a value outside its range.
inline FieldError out_of_range(std::string path, double value, const Range& r) {
  const bool interval = std::isfinite(r.lower) && std::isfinite(r.upper);
  std::string msg = path + " is " + Range::format(value) + ", expected " + (interval ? "a value in " : "a value ") +
                    r.to_string();
  return {std::move(path), std::move(msg)};
}

// Checks every visited scalar against its range; `prefix` is prepended to the names
// ("gait." gives "gait.duty_fore").
template <class P>
void check_ranges(const P& params, std::string_view prefix, std::vector<FieldError>& errors) {
  params.visit([&](std::string_view name, const double& v, const Range& r) {
    if (!r.contains(v)) errors.push_back(out_of_range(std::string(prefix) + std::string(name), v, r));
  });
}

// Several errors as one text, one sentence per line.
inline std::string join_messages(const std::vector<FieldError>& errors) {
  std::string out;
  for (const auto& e : errors) {
    if (!out.empty()) out += "\n";
    out += e.message;
  }
  return out;
}

}  // namespace pronk::param
