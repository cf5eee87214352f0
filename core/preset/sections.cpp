#include "preset/sections.h"

#include "preset/family_section.h"
#include "preset/optimization_section.h"

#include <array>

namespace pronk::preset {

namespace {

// All seven APS numbers are required: no default gait is a sensible guess for a preset.
void read_gait(const Json& j, Preset& p, std::vector<param::FieldError>& errors) {
  read_fields(j, "gait.", p.gait, Fields::Required, errors);
}
// A family preset's gait, motion and control are its members' (family_section.h).
Json write_gait(const Preset& p) { return p.family.empty() ? write_fields(p.gait) : Json(nullptr); }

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
Json write_motion(const Preset& p) { return p.family.empty() ? write_fields(p.motion) : Json(nullptr); }

// Controller, command and simulation: every key optional, defaults from starleth.md.
void read_control(const Json& j, Preset& p, std::vector<param::FieldError>& errors) {
  read_fields(j, "control.", p.control, Fields::Optional, errors);
}
Json write_control(const Preset& p) { return p.family.empty() ? write_fields(p.control) : Json(nullptr); }
void read_command(const Json& j, Preset& p, std::vector<param::FieldError>& errors) {
  Json numbers = j;
  read_command_extras(numbers, p, errors);
  read_fields(numbers, "command.", p.command, Fields::Optional, errors);
}
Json write_command(const Preset& p) {
  Json j = write_fields(p.command);
  write_command_extras(p, j);
  return j;
}
// "engine" is a name, not a number: read here, the numbers by read_fields.
void read_simulation(const Json& j, Preset& p, std::vector<param::FieldError>& errors) {
  if (j.is_object() && j.contains("engine")) {
    Json numbers = j;
    const Json engine = numbers["engine"];
    numbers.erase("engine");
    const auto kind = engine.is_string() ? sim::parse_engine(engine.get<std::string>()) : std::nullopt;
    if (kind)
      p.simulation.engine = *kind;
    else
      errors.push_back({"simulation.engine", "simulation.engine is " +
                                                 (engine.is_string() ? "\"" + engine.get<std::string>() + "\""
                                                                     : detail::describe_type(engine)) +
                                                 ", expected \"bullet\" or \"mujoco\""});
    read_fields(numbers, "simulation.", p.simulation, Fields::Optional, errors);
    return;
  }
  read_fields(j, "simulation.", p.simulation, Fields::Optional, errors);
}
// Written only when it is not the default, so that Bullet presets read as they always did.
Json write_simulation(const Preset& p) {
  Json j = write_fields(p.simulation);
  if (p.simulation.engine != sim::EngineKind::Bullet) j["engine"] = sim::engine_name(p.simulation.engine);
  return j;
}

constexpr std::array<Section, 8> kSections = {{
    {"gait", true, &read_gait, &write_gait},
    {"motion", false, &read_motion, &write_motion},
    {"control", false, &read_control, &write_control},
    {"command", false, &read_command, &write_command},
    {"simulation", false, &read_simulation, &write_simulation},
    {"optimization", false, &read_optimization, &write_optimization},
    {"family", false, &read_family, &write_family},
    {"provenance", false, &read_provenance, &write_provenance},
}};

}  // namespace

std::span<const Section> sections() { return kSections; }

}  // namespace pronk::preset
