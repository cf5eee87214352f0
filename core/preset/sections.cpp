#include "preset/sections.h"

#include <array>

namespace pronk::preset {

namespace {

// All seven APS numbers are required: no default gait is a sensible guess for a preset.
void read_gait(const Json& j, Preset& p, std::vector<param::FieldError>& errors) {
  read_fields(j, "gait.", p.gait, Fields::Required, errors);
}
Json write_gait(const Preset& p) { return write_fields(p.gait); }

// Every motion number may be left out (starleth.md's defaults). The hip height curves take
// as many knots as the file gives; an empty list is left to validate() to report.
void read_motion(const Json& j, Preset& p, std::vector<param::FieldError>& errors) {
  Json section = j;
  if (section.is_object()) {
    for (auto [key, knots] : {std::pair{"hip_height_fore_knots", &p.motion.hip_height_fore_knots},
                              std::pair{"hip_height_hind_knots", &p.motion.hip_height_hind_knots}}) {
      const auto it = section.find(key);
      if (it == section.end() || !it->is_array()) continue;
      knots->assign(it->size(), 0.0);
      if (it->empty()) section.erase(key);   // nothing to read; validate() names the problem
    }
  }
  read_fields(section, "motion.", p.motion, Fields::Optional, errors);
}
Json write_motion(const Preset& p) { return write_fields(p.motion); }

constexpr std::array<Section, 2> kSections = {{
    {"gait", true, &read_gait, &write_gait},
    {"motion", false, &read_motion, &write_motion},
}};

}  // namespace

std::span<const Section> sections() { return kSections; }

}  // namespace pronk::preset
