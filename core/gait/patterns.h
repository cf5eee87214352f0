#pragma once
// Built-in APS patterns, one for every gait class that classify() names, with the values
// of the paper's definitions (Section II-A) and of starleth.md where it has them. They are
// gait patterns only: a preset adds motion and control parameters to run one.
#include <span>
#include <string_view>

#include "gait/aps.h"

namespace pronk::gait {

struct Pattern {
  std::string_view name;         // "trot", used by `pronk gait --pattern`
  std::string_view description;  // where the numbers come from
  ApsParams aps;
};

std::span<const Pattern> builtin_patterns();
// nullptr if there is no pattern of that name.
const Pattern* find_pattern(std::string_view name);

}  // namespace pronk::gait
