#pragma once
// JSON <-> parameter struct through the struct's visit() (param/scalar.h): what every
// preset section uses, so a new section needs no parsing code of its own. A visited name
// maps to a place in the section's object: "kp" a key, "vmc.kp" a nested object,
// "knots[2]" an element of an array.
#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

#include "param/scalar.h"

namespace pronk::preset {

using Json = nlohmann::ordered_json;

namespace detail {
struct Step {
  std::string key;
  int index = -1;   // >= 0: an element of the array under key
};
std::vector<Step> split_name(std::string_view name);
enum class Lookup { Found, Missing, Mismatch };
// The value a name refers to in `section`: Missing if a key is absent, Mismatch if the
// structure is not what the name needs (an index past the end, a number where an object
// should be); compare_shape() reports the latter.
Lookup lookup(const Json& section, const std::vector<Step>& steps, const Json** out);
void put(Json& section, std::string_view name, double value);
// Reports every place where `actual` differs in structure from `shape` (the section as
// write_fields would write it): unknown keys, wrong types, arrays of the wrong length.
void compare_shape(const Json& actual, const Json& shape, const std::string& path,
                   std::vector<param::FieldError>& errors);
std::string describe_type(const Json& j);
// Adds "<path> is <j's type>, expected <expected>" unless `ok`; returns `ok`.
bool expect(const Json& j, bool ok, const std::string& path, const char* expected,
            std::vector<param::FieldError>& errors);
// Reads obj[key] into `out` if it is there; a value that is not a number is reported at
// `prefix` + key. The sections read outside read_fields (optimization, family) use it.
void read_number(const Json& obj, const char* key, const std::string& prefix, double& out,
                 std::vector<param::FieldError>& errors);
}  // namespace detail

enum class Fields { Required, Optional };

// Writes every scalar of `params` into a JSON object.
template <class P>
Json write_fields(const P& params) {
  Json j = Json::object();
  params.visit([&](std::string_view name, const double& v, const param::Range&) { detail::put(j, name, v); });
  return j;
}

// Reads every scalar of `params` that `section` has. Missing ones keep their value
// (Optional) or are reported (Required). Structural problems (unknown keys, a string for a
// number, a short array) are reported with the path `prefix` + name. Ranges are not
// checked here: the section's validate() does that, once, after reading.
template <class P>
void read_fields(const Json& section, std::string_view prefix, P& params, Fields fields,
                 std::vector<param::FieldError>& errors) {
  const std::string section_path(prefix.substr(0, prefix.empty() ? 0 : prefix.size() - 1));
  if (!section.is_object()) {
    errors.push_back({section_path, section_path + " is " + detail::describe_type(section) + ", expected an object"});
    return;
  }
  params.visit([&](std::string_view name, double& v, const param::Range& r) {
    const Json* j = nullptr;
    const auto found = detail::lookup(section, detail::split_name(name), &j);
    if (found == detail::Lookup::Found && j->is_number()) {
      v = j->get<double>();
    } else if (found == detail::Lookup::Missing && fields == Fields::Required) {
      const std::string path = std::string(prefix) + std::string(name);
      errors.push_back({path, path + " is missing, expected a number in " + r.to_string()});
    }
  });
  // Unknown keys and type errors, against the shape the struct writes (with its ranges for
  // the messages).
  std::vector<std::pair<std::string, param::Range>> ranges;
  const Json shape = write_fields(params);
  params.visit([&](std::string_view name, const double&, const param::Range& r) { ranges.emplace_back(name, r); });
  detail::compare_shape(section, shape, section_path, errors);
  // compare_shape names leaves by path; attach the expected range to type errors.
  for (auto& e : errors) {
    for (const auto& [name, r] : ranges) {
      const std::string path = std::string(prefix) + name;
      if (e.path == path && e.message.ends_with(", expected a number")) e.message += " in " + r.to_string();
    }
  }
}

}  // namespace pronk::preset
