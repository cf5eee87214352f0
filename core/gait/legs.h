#pragma once
// Leg order and the two planned leg states, shared by the schedule, the diagram and the
// motion generator. The order is StarlETH's (and model::Leg's): LF, RF, LH, RH.
#include <array>

namespace pronk::gait {

inline constexpr int kNumLegs = 4;
inline constexpr int LF = 0, RF = 1, LH = 2, RH = 3;
inline constexpr std::array<const char*, kNumLegs> kLegNames = {"LF", "RF", "LH", "RH"};

inline constexpr bool is_fore(int leg) { return leg == LF || leg == RF; }

enum class LegState { Stance, Swing };

}  // namespace pronk::gait
