#include "preset/family_section.h"

#include <cmath>
#include <limits>

namespace pronk::preset {

using detail::read_number;

void read_family(const Json& j, Preset& p, std::vector<param::FieldError>& errors) {
  if (!j.is_object()) {
    errors.push_back({"family", "family is " + detail::describe_type(j) + ", expected an object with \"members\""});
    return;
  }
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "blend_strides" && it.key() != "hysteresis" && it.key() != "members")
      errors.push_back({"family." + it.key(), "family." + it.key() + " is not a known field (blend_strides, hysteresis, members)"});
  read_number(j, "blend_strides", "family.", p.family.blend_strides, errors);
  read_number(j, "hysteresis", "family.", p.family.hysteresis, errors);
  const auto members = j.find("members");
  if (members == j.end() || !members->is_array() || members->empty()) {
    errors.push_back({"family.members", "family.members is " +
                                            (members == j.end() ? std::string("missing") : detail::describe_type(*members)) +
                                            ", expected a list of {\"preset\": file, \"speed_mps\": speed}"});
    return;
  }
  for (std::size_t i = 0; i < members->size(); ++i) {
    const Json& m = (*members)[i];
    const std::string at = "family.members[" + std::to_string(i) + "]";
    rollout::FamilyMember member;
    member.speed_mps = std::numeric_limits<double>::quiet_NaN();   // the member's own, once read
    if (!m.is_object() || !m.contains("preset") || !m["preset"].is_string()) {
      errors.push_back({at, at + " is " + detail::describe_type(m) + ", expected {\"preset\": file, \"speed_mps\": speed}"});
      continue;
    }
    for (auto it = m.begin(); it != m.end(); ++it)
      if (it.key() != "preset" && it.key() != "speed_mps")
        errors.push_back({at + "." + it.key(), at + "." + it.key() + " is not a known field (preset, speed_mps)"});
    member.source = m["preset"].get<std::string>();
    read_number(m, "speed_mps", at + ".", member.speed_mps, errors);
    p.family.members.push_back(std::move(member));
  }
}

Json write_family(const Preset& p) {
  if (p.family.empty()) return nullptr;
  Json members = Json::array();
  for (const auto& m : p.family.members) members.push_back({{"preset", m.source}, {"speed_mps", m.speed_mps}});
  return {{"blend_strides", p.family.blend_strides}, {"hysteresis", p.family.hysteresis}, {"members", members}};
}

bool says_auto_gait(const Json& root) {
  const auto c = root.find("command");
  if (c == root.end() || !c->is_object()) return false;
  const auto g = c->find("gait");
  return g != c->end() && g->is_string() && *g == "auto";
}

void read_command_extras(Json& j, Preset& p, std::vector<param::FieldError>& errors) {
  if (!j.is_object()) return;   // read_fields reports it
  if (const auto g = j.find("gait"); g != j.end()) {
    if (!g->is_string() || (*g != "auto" && *g != "fixed"))
      errors.push_back({"command.gait", "command.gait is " + (g->is_string() ? "\"" + g->get<std::string>() + "\"" : detail::describe_type(*g)) +
                                            ", expected \"auto\" (the speed picks the gait from the family) or \"fixed\""});
    j.erase("gait");
  }
  if (const auto s = j.find("schedule"); s != j.end()) {
    if (!s->is_array()) {
      errors.push_back({"command.schedule", "command.schedule is " + detail::describe_type(*s) +
                                                ", expected a list of [gait time s, forward speed m/s]"});
    } else {
      for (std::size_t i = 0; i < s->size(); ++i) {
        const Json& k = (*s)[i];
        if (!k.is_array() || k.size() != 2 || !k[0].is_number() || !k[1].is_number()) {
          const std::string at = "command.schedule[" + std::to_string(i) + "]";
          errors.push_back({at, at + " is " + detail::describe_type(k) + ", expected [gait time s, forward speed m/s]"});
          continue;
        }
        p.command.schedule.push_back({k[0].get<double>(), k[1].get<double>()});
      }
    }
    j.erase("schedule");
  }
}

void write_command_extras(const Preset& p, Json& j) {
  if (!p.family.empty()) j["gait"] = "auto";
  if (!p.command.schedule.empty()) {
    Json s = Json::array();
    for (const auto& k : p.command.schedule) s.push_back({k.t_s, k.forward_mps});
    j["schedule"] = s;
  }
}

void resolve_family(Preset& p, const std::filesystem::path& base_dir, bool had_gait, bool auto_gait,
                    const MemberLoader& load_member, std::vector<param::FieldError>& errors) {
  if (p.family.empty()) {
    if (auto_gait)
      errors.push_back({"command.gait", "command.gait is \"auto\" but the preset has no \"family\" to pick gaits from"});
    return;
  }
  if (!auto_gait)
    errors.push_back({"family", "family: the members are picked by speed only with \"command\": {\"gait\": \"auto\"}"});
  if (had_gait)
    errors.push_back({"gait", "gait: a preset with a family takes its gait, motion and control from the members, "
                              "expected no \"gait\", \"motion\" or \"control\" section"});
  bool all_read = true;
  for (std::size_t i = 0; i < p.family.members.size(); ++i) {
    rollout::FamilyMember& m = p.family.members[i];
    const std::string at = "family.members[" + std::to_string(i) + "].preset";
    const std::filesystem::path path = std::filesystem::path(m.source).is_absolute() ? std::filesystem::path(m.source)
                                                                                     : base_dir / m.source;
    Preset member;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {   // not /dev/stdin, not a folder
      errors.push_back({at, at + ": " + path.string() + (std::filesystem::exists(path, ec) ? " is not a file" : " does not exist") +
                                ", expected a preset file"});
      all_read = false;
      continue;
    }
    try {
      member = load_member(path);
    } catch (const PresetError& e) {
      for (const auto& err : e.errors()) errors.push_back({at, at + ": " + e.source() + ": " + err.message});
      all_read = false;
      continue;
    }
    if (member.robot != p.robot) {
      errors.push_back({at, at + ": " + path.string() + " is for robot '" + (member.robot.empty() ? "starleth" : member.robot) +
                                "', the family for '" + (p.robot.empty() ? "starleth" : p.robot) + "'"});
      all_read = false;
      continue;
    }
    m.path = std::filesystem::absolute(path, ec).lexically_normal().string();
    m.name = member.name.empty() ? path.stem().string() : member.name;
    m.gait = member.gait;
    m.motion = member.motion;
    m.control = member.control;
    if (std::isnan(m.speed_mps))
      m.speed_mps = member.command.schedule.empty() ? member.command.forward_end_mps : member.command.schedule.back().forward_mps;
  }
  if (!all_read || !p.family.validate().empty()) return;   // validate() reports the rest
  const rollout::FamilyPick start = p.family.pick(p.command.at(0.0, 1.0).forward_mps);
  p.gait = start.gait;
  p.motion = start.motion;
  p.control = start.control;
}

}  // namespace pronk::preset
