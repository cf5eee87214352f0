#pragma once
// The APS gait pattern parameters of the paper's Section II-A (after Abourachid's
// anteroposterior sequence): seven numbers describe the footfalls of all four legs.
//   LF touches down at t = 0 and every D_f; RF at FL * D_f after LF;
//   LH at PL * D_f after LF; RH at HL * D_h after LH; the hind pair repeats every D_h.
// Lags are fractions of a cycle, so 1 means the same as 0 (a pace's PL = 100 %).
#include <string_view>
#include <vector>

#include "param/scalar.h"

namespace pronk::gait {

struct ApsParams {
  double cycle_fore_s = 0.8;   // D_f: time between two touch-downs of LF
  double cycle_hind_s = 0.8;   // D_h: the hind pair's own cycle (== D_f in steady state)
  double duty_fore = 0.5;      // DF_f: stance fraction of D_f, both fore legs
  double duty_hind = 0.5;      // DF_h: stance fraction of D_h, both hind legs
  double lag_fore = 0.5;       // FL: RF touch-down after LF, fraction of D_f
  double lag_pair = 0.5;       // PL: LH touch-down after LF, fraction of D_f
  double lag_hind = 0.5;       // HL: RH touch-down after LH, fraction of D_h
  // The defaults are starleth.md's walking trot at rest (T 0.8 s, duty 0.5, all lags 0.5).

  bool operator==(const ApsParams&) const = default;

  // Range errors with paths under `prefix` ("gait."); empty when valid.
  std::vector<param::FieldError> validate(std::string_view prefix = "gait.") const;

  // Steady-state locomotion has one clock for both pairs (D_h == D_f).
  bool steady() const { return cycle_hind_s == cycle_fore_s; }

  // Every scalar with its preset key and valid range (see param/scalar.h). ApsParams
  // stays a plain aggregate of its seven numbers (brace-initialised everywhere), so it
  // spells out the visit() pair rather than deriving from param::Visitable.
  template <class F>
  void visit(F&& f) {
    visit_impl(*this, f);
  }
  template <class F>
  void visit(F&& f) const {
    visit_impl(*this, f);
  }

 private:
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    // Bounded on both sides: the diagram's figures step through every touch-down of both
    // pairs over 100 fore cycles, so D_f / D_h far from 1 (1e9 s against 0.8 s) would
    // take forever; no legged gait has a cycle outside 0.05-60 s.
    const param::Range cycle = param::with_typical(param::closed(0.05, 60.0), 0.2, 3.0);
    // A duty factor of 1 keeps the pair on the ground for the whole cycle: standing.
    const param::Range duty = param::with_typical(param::open_closed(0.0, 1.0), 0.1, 0.9);
    const param::Range lag = param::closed(0.0, 1.0);
    f(std::string_view("cycle_fore_s"), s.cycle_fore_s, cycle);
    f(std::string_view("cycle_hind_s"), s.cycle_hind_s, cycle);
    f(std::string_view("duty_fore"), s.duty_fore, duty);
    f(std::string_view("duty_hind"), s.duty_hind, duty);
    f(std::string_view("lag_fore"), s.lag_fore, lag);
    f(std::string_view("lag_pair"), s.lag_pair, lag);
    f(std::string_view("lag_hind"), s.lag_hind, lag);
  }
};

// x - floor(x), in [0, 1): lags and phases are taken modulo one cycle.
double wrap01(double x);

}  // namespace pronk::gait
