#include "gait/patterns.h"

#include <array>

namespace pronk::gait {

namespace {

constexpr ApsParams steady(double cycle_s, double duty, double lag_fore, double lag_pair, double lag_hind) {
  return {cycle_s, cycle_s, duty, duty, lag_fore, lag_pair, lag_hind};
}

// Where starleth.md gives no cycle or duty factor (the paper lets the optimizer find them),
// the values are plain starting points: a duty factor below 50 % for the running gaits,
// so that they have flight phases, and cycles near the trot's.
constexpr std::array<Pattern, 11> kPatterns = {{
    {"stand", "all four legs in stance (duty factors 1): the controller holds the body still",
     steady(0.8, 1.0, 0.5, 0.5, 0.5)},
    {"static_walk_lateral", "starleth.md static lateral walk: T 3 s, duty 0.77, FL = HL 0.5, PL 0.75",
     steady(3.0, 0.77, 0.5, 0.75, 0.5)},
    {"static_walk_diagonal", "the lateral walk with PL 0.25 (< 50 %: diagonal sequence)",
     steady(3.0, 0.77, 0.5, 0.25, 0.5)},
    {"trot", "starleth.md walking trot at rest: T 0.8 s, duty 0.5, FL = PL = HL 0.5",
     steady(0.8, 0.5, 0.5, 0.5, 0.5)},
    {"flying_trot", "the paper's running trot (Section IV-A): duty 0.3, FL = PL = HL 0.5, T 0.5 s start",
     steady(0.5, 0.3, 0.5, 0.5, 0.5)},
    {"pace", "Section II-A: FL = HL 0.5, PL 100 %; T and duty as the walking trot",
     steady(0.8, 0.5, 0.5, 1.0, 0.5)},
    {"pronk", "Section II-A: all lags 0; duty 0.5, T 0.5 s start", steady(0.5, 0.5, 0.0, 0.0, 0.0)},
    {"bound", "Section II-A: FL = HL 0, PL varied (0.5); duty 0.4, T 0.5 s start",
     steady(0.5, 0.4, 0.0, 0.5, 0.0)},
    {"half_bound", "hind pair in phase (HL 0), fore pair split (FL 0.1), PL 0.5; duty 0.4, T 0.5 s",
     steady(0.5, 0.4, 0.1, 0.5, 0.0)},
    {"transverse_gallop", "FL = HL 0.15 (< 50 %, same lead in both pairs), PL 0.55; duty 0.3, T 0.4 s",
     steady(0.4, 0.3, 0.15, 0.55, 0.15)},
    {"rotary_gallop", "FL 0.15, HL 0.85 (opposite leads: RH before LH), PL 0.6; duty 0.3, T 0.4 s",
     steady(0.4, 0.3, 0.15, 0.6, 0.85)},
}};

}  // namespace

std::span<const Pattern> builtin_patterns() { return kPatterns; }

const Pattern* find_pattern(std::string_view name) {
  for (const auto& p : kPatterns)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace pronk::gait
