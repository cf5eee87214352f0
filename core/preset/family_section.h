#pragma once
// The preset sections of the automatic gait: "family" (the members, by reference to their
// preset files) and the command's "gait" and "schedule" keys. A family preset's file:
//   "command": {"gait": "auto", "schedule": [[0, 0.0], [20, 0.5], [40, 0.0]]},
//   "family": {"blend_strides": 1, "hysteresis": 0.1,
//              "members": [{"preset": "static_walk.json", "speed_mps": 0.1}, ...]}
// A member's "speed_mps" defaults to its preset's commanded end speed. Members are
// resolved (read, checked, their gait, motion and control copied) by resolve_family once
// the whole file is read, relative to the family preset's folder.
#include <filesystem>
#include <functional>
#include <vector>

#include "param/scalar.h"
#include "preset/json_fields.h"
#include "preset/preset.h"

namespace pronk::preset {

void read_family(const Json& section, Preset& p, std::vector<param::FieldError>& errors);
Json write_family(const Preset& p);   // null without a family

// The command's keys that are not numbers: "gait" ("auto" or "fixed"; checked here, a
// preset has a family exactly when it says "auto") and "schedule". Removes them from
// `numbers` after reading.
void read_command_extras(Json& numbers, Preset& p, std::vector<param::FieldError>& errors);
void write_command_extras(const Preset& p, Json& section);
// Whether a preset file's command says "gait": "auto".
bool says_auto_gait(const Json& root);

// Reads every member's preset file (relative paths from `base_dir`), checks that it is
// for the same robot and holds no family itself, and copies its parameters; then sets
// the preset's own gait, motion and control to the family's pick at the command's first
// speed. `had_gait`: the file has its own "gait" section, which a family preset must not;
// `auto_gait`: it says "gait": "auto", which a preset has exactly with a family.
// `load_member` reads one member file and throws PresetError, also when the file holds a
// family itself (which also ends a family that names itself).
using MemberLoader = std::function<Preset(const std::filesystem::path&)>;
void resolve_family(Preset& p, const std::filesystem::path& base_dir, bool had_gait, bool auto_gait,
                    const MemberLoader& load_member, std::vector<param::FieldError>& errors);

}  // namespace pronk::preset
