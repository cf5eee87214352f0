#pragma once
// The sections of a preset file, one entry each: its key, whether a file must have it, and
// how it is read and written (usually read_fields / write_fields on the section's
// parameter struct). A new section is a member of Preset, its visit() prefix there, and
// one entry in sections.cpp.
#include <span>
#include <vector>

#include "param/scalar.h"
#include "preset/json_fields.h"
#include "preset/preset.h"

namespace pronk::preset {

struct Section {
  const char* key;
  bool required;
  // Reads the section's object into `p`, adding structural errors (paths "key.field").
  void (*read)(const Json& section, Preset& p, std::vector<param::FieldError>& errors);
  Json (*write)(const Preset& p);
};

std::span<const Section> sections();

}  // namespace pronk::preset
