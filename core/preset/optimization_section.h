#pragma once
// The preset's "optimization" and "provenance" sections (issue 5): free parameters with
// their bounds, ties, cost weights and targets, budget, seed, curriculum; and where an
// optimized preset came from. Unlike the other sections they hold names and lists, so
// they are read by hand rather than through visit().
#include <vector>

#include "param/scalar.h"
#include "preset/json_fields.h"
#include "preset/preset.h"

namespace pronk::preset {

void read_optimization(const Json& j, Preset& p, std::vector<param::FieldError>& errors);
Json write_optimization(const Preset& p);
void read_provenance(const Json& j, Preset& p, std::vector<param::FieldError>& errors);
Json write_provenance(const Preset& p);   // null when the preset has none

// Free-parameter names that are no parameter of the setup, bounds outside a parameter's
// valid set, ties between unknown names (paths under "optimization.").
std::vector<param::FieldError> validate_optimization(const Preset& p);

}  // namespace pronk::preset
