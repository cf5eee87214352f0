#include "preset/preset.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "io/atomic_file.h"
#include "io/json_depth.h"
#include "io/one_line.h"
#include "io/read_file.h"
#include "preset/family_section.h"
#include "preset/optimization_section.h"
#include "preset/sections.h"

namespace pronk::preset {

namespace {

std::string lines(const std::string& source, const std::vector<param::FieldError>& errors) {
  std::string out;
  for (const auto& e : errors) {
    if (!out.empty()) out += "\n";
    out += source + ": " + e.message;
  }
  return out;
}

[[noreturn]] void fail(const std::string& source, std::string message, std::string path = {}) {
  throw PresetError(source, {{std::move(path), std::move(message)}});
}

// nlohmann's messages start with "[json.exception.parse_error.101] "; the rest (line,
// column, what was expected) is what a person needs.
std::string without_exception_tag(const char* what) {
  std::string s(what);
  const auto close = s.find("] ");
  return s.rfind("[json.exception.", 0) == 0 && close != std::string::npos ? s.substr(close + 2) : s;
}

// Where a number nlohmann could not hold (1e999 overflows a double) stands in the text,
// and after which key: nlohmann names the literal but not its place.
std::string locate_number(std::string_view text, const std::string& literal) {
  std::size_t at = text.find(literal);
  while (at != std::string_view::npos) {
    std::size_t b = at;
    while (b > 0 && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
    if (b > 0 && (text[b - 1] == ':' || text[b - 1] == '[' || text[b - 1] == ',')) break;
    at = text.find(literal, at + 1);
  }
  if (at == std::string_view::npos) return "";
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  std::string where = " at line " + std::to_string(line);
  const std::size_t colon = text.rfind(':', at);
  if (colon != std::string_view::npos) {
    const std::size_t close = text.rfind('"', colon);
    const std::size_t open = close == std::string_view::npos || close == 0 ? std::string_view::npos : text.rfind('"', close - 1);
    if (open != std::string_view::npos) where += ", the value of \"" + std::string(text.substr(open + 1, close - open - 1)) + "\"";
  }
  return where;
}

void read_text_field(const Json& root, const char* key, std::string& out, std::vector<param::FieldError>& errors) {
  const auto it = root.find(key);
  if (it == root.end()) return;
  if (it->is_string())
    out = it->get<std::string>();
  else
    errors.push_back({key, std::string(key) + " is " + detail::describe_type(*it) + ", expected a string"});
}

Preset load_impl(const std::filesystem::path& path, bool member);

// `member`: the file is read as a family's member, which must be one gait.
Preset from_json(const Json& root, const std::string& source, const std::filesystem::path& base_dir, bool member) {
  if (!root.is_object()) fail(source, "the file is " + detail::describe_type(root) + ", expected a JSON object");
  const auto schema = root.find("schema");
  if (schema == root.end()) fail(source, "schema is missing, expected \"schema\": " + std::to_string(kSchemaVersion), "schema");
  if (!schema->is_number() || schema->get<double>() != kSchemaVersion)
    fail(source,
         "schema is " + (schema->is_number() ? schema->dump() : detail::describe_type(*schema)) + ", expected " +
             std::to_string(kSchemaVersion) + " (the only preset schema this pronk reads)",
         "schema");

  Preset p;
  std::vector<param::FieldError> errors;
  read_text_field(root, "name", p.name, errors);
  read_text_field(root, "description", p.description, errors);
  read_text_field(root, "robot", p.robot, errors);
  for (const Section& s : sections()) {
    const auto it = root.find(s.key);
    if (it != root.end())
      s.read(*it, p, errors);
    else if (s.required && !root.contains("family"))   // a family's members have the gait
      errors.push_back({s.key, std::string(s.key) + " is missing, expected the \"" + s.key + "\" section"});
  }
  for (auto it = root.begin(); it != root.end(); ++it) {
    bool known = it.key() == "schema" || it.key() == "name" || it.key() == "description" || it.key() == "robot";
    for (const Section& s : sections()) known |= it.key() == s.key;
    if (!known) errors.push_back({it.key(), it.key() + " is not a known field"});
  }
  if (member && root.contains("family"))
    fail(source, "family: the file is a family itself, expected a preset of one gait as a family's member", "family");
  if (errors.empty())
    resolve_family(p, base_dir, root.contains("gait") || root.contains("motion") || root.contains("control"),
                   says_auto_gait(root), [](const std::filesystem::path& m) { return load_impl(m, true); }, errors);
  if (errors.empty())
    for (auto& e : p.validate()) errors.push_back(std::move(e));
  if (!errors.empty()) throw PresetError(source, std::move(errors));
  return p;
}

}  // namespace

std::vector<param::FieldError> Preset::validate() const {
  auto errors = setup().validate();
  for (auto& e : validate_optimization(*this)) errors.push_back(std::move(e));
  return errors;
}

namespace {
// Messages quote the file's keys and the bytes the JSON parser stopped at: one line each.
std::vector<param::FieldError> one_line_each(std::vector<param::FieldError> errors) {
  for (auto& e : errors) e.message = io::one_line(e.message);
  return errors;
}
}  // namespace

// The base is built first: it gets the messages made one line there, the members after it.
PresetError::PresetError(std::string source, std::vector<param::FieldError> errors)
    : std::runtime_error(lines(source, errors = one_line_each(std::move(errors)))),
      source_(std::move(source)),
      errors_(std::move(errors)) {}

namespace {
Preset parse_impl(std::string_view text, const std::string& source, const std::filesystem::path& base_dir, bool member) {
  if (io::json_nesting_depth(text) > io::kMaxJsonDepth)
    fail(source, "arrays and objects nest deeper than " + std::to_string(io::kMaxJsonDepth) +
                     " levels: not a preset (its sections nest 4 levels)");
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    fail(source, "not valid JSON: " + without_exception_tag(e.what()));
  } catch (const Json::out_of_range& e) {
    // "number overflow parsing '1e999'": a number beyond the range of a double.
    const std::string what = e.what();
    const auto q0 = what.find('\''), q1 = what.rfind('\'');
    const std::string literal = q0 != std::string::npos && q1 > q0 ? what.substr(q0 + 1, q1 - q0 - 1) : "";
    fail(source, "the number " + (literal.empty() ? std::string("") : literal + " ") + "is beyond the range of a double" +
                     locate_number(text, literal) + " (expected a finite number)");
  } catch (const Json::exception& e) {
    fail(source, "not valid JSON: " + without_exception_tag(e.what()));
  }
  return from_json(root, source, base_dir, member);
}

Preset load_impl(const std::filesystem::path& path, bool member) {
  // A preset is a few KB; the cap turns a wrong path (/dev/zero, a video) into one line.
  std::string text;
  try {
    text = io::read_file(path, kMaxPresetBytes, "preset file");
  } catch (const io::IoError& e) {
    const std::string m = e.what(), prefix = io::one_line(path.string()) + ": ";
    fail(path.string(), m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m);
  }
  return parse_impl(text, path.string(), path.parent_path(), member);
}
}  // namespace

Preset parse(std::string_view text, const std::string& source, const std::filesystem::path& base_dir) {
  return parse_impl(text, source, base_dir, false);
}

Preset load(const std::filesystem::path& path) { return load_impl(path, false); }

namespace {
// nlohmann's dump(2) puts every array element on its own line; presets are edited by
// hand, so arrays of numbers stay on one line ("hip_height_fore_knots": [0.0, 0.01, ...]).
void pretty(const Json& j, int indent, std::string& out) {
  const std::string pad(indent + 2, ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += pad + Json(it.key()).dump() + ": ";
      pretty(it.value(), indent + 2, out);
    }
    out += '\n';
    out.append(static_cast<std::size_t>(indent), ' ');
    out += '}';
  } else if (j.is_array() && !j.empty()) {
    out += "[";
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i) out += ", ";
      pretty(j[i], indent, out);
    }
    out += "]";
  } else {
    out += j.dump();
  }
}
}  // namespace

std::string to_json_text(const Preset& p) {
  Json root = Json::object();
  root["schema"] = kSchemaVersion;
  if (!p.name.empty()) root["name"] = p.name;
  if (!p.description.empty()) root["description"] = p.description;
  if (!p.robot.empty()) root["robot"] = p.robot;
  for (const Section& s : sections()) {
    Json section = s.write(p);
    if (!section.is_null()) root[s.key] = std::move(section);   // e.g. no provenance yet
  }
  std::string out;
  pretty(root, 0, out);
  return out + "\n";
}

void save(const Preset& p, const std::filesystem::path& path) {
  const std::string source = path.string();
  if (auto errors = p.validate(); !errors.empty()) throw PresetError(source, std::move(errors));
  // A family saved into another folder names its members from there.
  Preset out = p;
  std::error_code ec;
  const auto folder = std::filesystem::absolute(path, ec).parent_path();
  for (auto& m : out.family.members)
    if (!m.path.empty()) m.source = std::filesystem::path(m.path).lexically_relative(folder).string();
  try {
    io::write_file_atomically(path, to_json_text(out));
  } catch (const io::IoError& e) {
    // The message starts with the path, which PresetError puts in front already.
    std::string why = e.what();
    if (why.rfind(source + " ", 0) == 0) why.erase(0, source.size() + 1);
    fail(source, why);
  }
}

}  // namespace pronk::preset
