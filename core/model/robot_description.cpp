// Reading robot.json: the joint naming and the robot's figures, each field checked.
#include "model/robot_description.h"

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "io/json_depth.h"
#include "io/one_line.h"
#include "io/read_file.h"

namespace pronk::model {
namespace {

using nlohmann::json;

struct Reader {
  std::string source;

  [[noreturn]] void fail(const std::string& what) const { throw ModelError(io::one_line(source + ": " + what)); }

  double number(const json& v, const std::string& field, double lo, double hi) const {
    if (!v.is_number()) fail(field + ": expected a number in [" + fmt(lo) + ", " + fmt(hi) + "]");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(field + ": " + fmt(x) + " is outside [" + fmt(lo) + ", " + fmt(hi) + "]");
    return x;
  }

  std::string text(const json& v, const std::string& field) const {
    if (!v.is_string() || v.get<std::string>().empty()) fail(field + ": expected a non-empty string");
    return v.get<std::string>();
  }

  static std::string fmt(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
  }

  void figures(const json& f, RobotFigures& out) const {
    if (!f.is_object()) fail("figures: expected an object");
    for (auto it = f.begin(); it != f.end(); ++it) {
      const std::string key = it.key(), field = "figures." + key;
      const json& v = it.value();
      if (key == "controller_clamp_nm") out.controller_clamp_nm = number(v, field, 0.01, 1e4);
      else if (key == "power_limit_w") out.power_limit_w = number(v, field, 0.01, 1e6);
      else if (key == "power_penalty_from_w") out.power_penalty_from_w = number(v, field, 0.0, 1e6);
      else if (key == "speed_penalty_from_radps") out.speed_penalty_from_radps = number(v, field, 0.0, 1e4);
      else if (key == "fall_height_m") out.fall_height_m = number(v, field, 0.0, 10.0);
      else if (key == "push_force_n") out.push_force_n = number(v, field, 0.0, 1e5);
      else if (key == "step_height_m") out.step_height_m = number(v, field, 0.0, 1.0);
      else if (key == "payload_kg") out.payload_kg = number(v, field, 0.0, 1e4);
      else if (key == "payload_offset_m") {
        if (!v.is_array() || v.size() != 3) fail(field + ": expected three numbers [x, y, z] in [-5, 5]");
        for (int k = 0; k < 3; ++k)
          out.payload_offset_m[k] = number(v[k], field + "[" + std::to_string(k) + "]", -5.0, 5.0);
      } else {
        fail(field + ": unknown figure (known: controller_clamp_nm, power_limit_w, power_penalty_from_w, "
                     "speed_penalty_from_radps, fall_height_m, push_force_n, step_height_m, payload_kg, "
                     "payload_offset_m)");
      }
    }
  }

  void legs(const json& l, JointNaming& out) const {
    if (!l.is_object()) fail("legs: expected an object with LF, RF, LH and RH");
    for (auto it = l.begin(); it != l.end(); ++it) {
      int leg = -1;
      for (int i = 0; i < kNumLegs; ++i)
        if (it.key() == kLegNames[i]) leg = i;
      if (leg < 0) fail("legs." + it.key() + ": unknown leg (expected LF, RF, LH, RH)");
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const std::string field = std::string("legs.") + kLegNames[leg];
      if (!l.contains(kLegNames[leg])) fail(field + ": missing (three joint names: HAA, HFE, KFE)");
      const json& names = l[kLegNames[leg]];
      if (!names.is_array() || names.size() != kJointsPerLeg)
        fail(field + ": expected three joint names (HAA, HFE, KFE)");
      for (int k = 0; k < kJointsPerLeg; ++k)
        out.joints[leg * kJointsPerLeg + k] = text(names[k], field + "[" + std::to_string(k) + "]");
    }
  }
};

}  // namespace

RobotDescription parse_description(std::string_view text, const std::filesystem::path& dir,
                                   const std::string& source) {
  Reader r{source};
  if (io::json_nesting_depth(text) > io::kMaxJsonDepth) r.fail("nested deeper than any robot description");
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    r.fail(std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) r.fail("expected a JSON object");
  RobotDescription d;
  d.dir = dir;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string& key = it.key();
    if (key == "schema") {
      if (!it.value().is_number_integer() || it.value().get<long long>() != 1) r.fail("schema: expected 1");
    } else if (key == "name") {
      d.name = r.text(it.value(), "name");
    } else if (key == "description" || key == "sources") {
      // for people
    } else if (key == "urdf") {
      d.urdf = dir / r.text(it.value(), "urdf");
    } else if (key == "legs") {
      r.legs(it.value(), d.naming);
    } else if (key == "figures") {
      r.figures(it.value(), d.figures);
    } else {
      r.fail(key + ": unknown key (expected schema, name, description, sources, urdf, legs, figures)");
    }
  }
  if (d.urdf.empty()) r.fail("urdf: missing (the robot's URDF file, relative to " + dir.string() + ")");
  if (d.name.empty()) d.name = dir.filename().string();
  return d;
}

RobotDescription load_description(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kRobotDescriptionFile;
  std::string text;
  try {
    text = io::read_text_file(file, std::size_t{1} << 20, "robot description");
  } catch (const io::IoError& e) {
    throw ModelError(e.what());
  }
  return parse_description(text, dir, file.string());
}

std::filesystem::path shipped_robots_dir() {
  if (const char* dir = std::getenv("PRONK_DATA_DIR")) return std::filesystem::path(dir) / "assets";
  return std::filesystem::path(PRONK_SOURCE_DIR) / "assets";
}

std::filesystem::path resolve_robot_dir(const std::string& robot) {
  std::error_code ec;
  if (std::filesystem::is_directory(robot, ec)) return robot;
  const bool plain_name = !robot.empty() && robot.find('/') == std::string::npos && robot != "." && robot != "..";
  if (plain_name) {
    const auto shipped = shipped_robots_dir() / robot;
    if (std::filesystem::is_regular_file(shipped / kRobotDescriptionFile, ec)) return shipped;
  }
  throw ModelError(io::one_line("robot '" + robot + "': no such folder, and no shipped robot of that name (" +
                                shipped_robots_dir().string() + "/<name>/robot.json)"));
}

RobotModel RobotModel::load_robot(const std::filesystem::path& dir) {
  const RobotDescription d = load_description(dir);
  RobotModel m = load(d.urdf, d.naming);
  m.set_description(d.name, d.figures, dir);
  return m;
}

}  // namespace pronk::model
