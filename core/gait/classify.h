#pragma once
// Names the gait an APS pattern describes, with the definitions of the paper's Section II-A:
// symmetrical gaits have FL = HL = 50 %; among them the trot has PL = 50 %, the pace 100 %
// (== 0), and walks are lateral-sequence for PL > 50 %, diagonal-sequence for PL < 50 %;
// the pronk has all lags 0; a bound has FL = HL = 0 and another PL; gallops have FL and HL
// below 50 %.
//
// Refinements the paper leaves implicit:
// - "Static" walk means statically stable: at least three legs in planned stance at every
//   moment. A symmetrical pattern with other lags and fewer legs down is "other".
// - Transverse vs rotary gallop: in APS terms FL and HL say which leg of each pair leads.
//   Both below 50 % (or both above) is the same order in both pairs, the transverse
//   gallop; one below and one above is the rotary gallop (the sequence goes around the
//   body). The paper's "both smaller than 50 %" covers the transverse case.
// - The half bound has one pair in phase (FL or HL = 0) and the other not.
// - A trot with a planned flight phase (no leg in stance for at least 3 % of the cycle) is
//   the flying trot: the paper's running trot, which the atlas ranks apart from the trot.
//   Less is a trot whose duty factor sits a hair under 50 %.
// Lags count as equal to a defining value within `tolerance` cycles, so optimized values a
// hair off 50 % still read as a trot. Unsteady patterns (D_h != D_f) are "other".
#include <string_view>

#include "gait/aps.h"

namespace pronk::gait {

enum class GaitClass {
  Stand,   // duty factors of 1: every leg always in stance
  StaticWalkLateral,
  StaticWalkDiagonal,
  Trot,
  FlyingTrot,   // a trot with flight phases
  Pace,
  Pronk,
  Bound,
  HalfBound,
  TransverseGallop,
  RotaryGallop,
  Other,
};

inline constexpr double kLagTolerance = 0.02;   // cycles
inline constexpr double kMinFlyingTrotFlight = 0.03;   // share of the cycle

GaitClass classify(const ApsParams& aps, double tolerance = kLagTolerance);
// Symmetrical (Hildebrand): both pairs' legs half a cycle apart, in steady state.
bool is_symmetrical(const ApsParams& aps, double tolerance = kLagTolerance);

// "static_walk_lateral", "trot", ...: the stable identifier used in JSON output.
std::string_view class_name(GaitClass c);
// "static walk (lateral sequence)", "trot", ...: for people.
std::string_view class_label(GaitClass c);

// Distance of two lags on the cycle (1 == 0), in [0, 0.5].
double lag_distance(double a, double b);

}  // namespace pronk::gait
