#include "gait/classify.h"

#include <algorithm>
#include <cmath>

#include "gait/diagram.h"

namespace pronk::gait {

double lag_distance(double a, double b) {
  const double d = wrap01(a - b);
  return std::min(d, 1.0 - d);
}

bool is_symmetrical(const ApsParams& a, double tol) {
  return a.steady() && lag_distance(a.lag_fore, 0.5) <= tol && lag_distance(a.lag_hind, 0.5) <= tol;
}

GaitClass classify(const ApsParams& a, double tol) {
  if (a.duty_fore >= 1.0 && a.duty_hind >= 1.0) return GaitClass::Stand;
  if (!a.steady()) return GaitClass::Other;
  const auto near = [tol](double lag, double value) { return lag_distance(lag, value) <= tol; };
  if (is_symmetrical(a, tol)) {
    if (near(a.lag_pair, 0.5)) return gait_figures(a).flight_fraction >= kMinFlyingTrotFlight ? GaitClass::FlyingTrot : GaitClass::Trot;
    if (near(a.lag_pair, 0.0)) return GaitClass::Pace;
    if (gait_figures(a).min_legs_in_stance < 3) return GaitClass::Other;
    return wrap01(a.lag_pair) > 0.5 ? GaitClass::StaticWalkLateral : GaitClass::StaticWalkDiagonal;
  }
  const bool fore_in_phase = near(a.lag_fore, 0.0), hind_in_phase = near(a.lag_hind, 0.0);
  if (fore_in_phase && hind_in_phase) return near(a.lag_pair, 0.0) ? GaitClass::Pronk : GaitClass::Bound;
  if (fore_in_phase || hind_in_phase) {
    // The other pair split, but not half a cycle apart (that would be a fore or hind trot).
    const double other = fore_in_phase ? a.lag_hind : a.lag_fore;
    return near(other, 0.5) ? GaitClass::Other : GaitClass::HalfBound;
  }
  if (near(a.lag_fore, 0.5) || near(a.lag_hind, 0.5)) return GaitClass::Other;
  const bool fore_left_leads = wrap01(a.lag_fore) < 0.5, hind_left_leads = wrap01(a.lag_hind) < 0.5;
  return fore_left_leads == hind_left_leads ? GaitClass::TransverseGallop : GaitClass::RotaryGallop;
}

std::string_view class_name(GaitClass c) {
  switch (c) {
    case GaitClass::Stand: return "stand";
    case GaitClass::StaticWalkLateral: return "static_walk_lateral";
    case GaitClass::StaticWalkDiagonal: return "static_walk_diagonal";
    case GaitClass::Trot: return "trot";
    case GaitClass::FlyingTrot: return "flying_trot";
    case GaitClass::Pace: return "pace";
    case GaitClass::Pronk: return "pronk";
    case GaitClass::Bound: return "bound";
    case GaitClass::HalfBound: return "half_bound";
    case GaitClass::TransverseGallop: return "transverse_gallop";
    case GaitClass::RotaryGallop: return "rotary_gallop";
    case GaitClass::Other: return "other";
  }
  return "other";
}

std::string_view class_label(GaitClass c) {
  switch (c) {
    case GaitClass::Stand: return "stand";
    case GaitClass::StaticWalkLateral: return "static walk (lateral sequence)";
    case GaitClass::StaticWalkDiagonal: return "static walk (diagonal sequence)";
    case GaitClass::Trot: return "trot";
    case GaitClass::FlyingTrot: return "flying trot";
    case GaitClass::Pace: return "pace";
    case GaitClass::Pronk: return "pronk";
    case GaitClass::Bound: return "bound";
    case GaitClass::HalfBound: return "half bound";
    case GaitClass::TransverseGallop: return "transverse gallop";
    case GaitClass::RotaryGallop: return "rotary gallop";
    case GaitClass::Other: return "other";
  }
  return "other";
}

}  // namespace pronk::gait
