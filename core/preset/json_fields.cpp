#include "preset/json_fields.h"

#include <charconv>

namespace pronk::preset::detail {

std::vector<Step> split_name(std::string_view name) {
  std::vector<Step> steps;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t dot = name.find('.', start);
    std::string_view token = name.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    Step s;
    const std::size_t bracket = token.find('[');
    if (bracket != std::string_view::npos && token.back() == ']') {
      const std::string_view digits = token.substr(bracket + 1, token.size() - bracket - 2);
      std::from_chars(digits.data(), digits.data() + digits.size(), s.index);
      token = token.substr(0, bracket);
    }
    s.key = std::string(token);
    steps.push_back(std::move(s));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return steps;
}

Lookup lookup(const Json& section, const std::vector<Step>& steps, const Json** out) {
  const Json* node = &section;
  for (const Step& s : steps) {
    if (!node->is_object()) return Lookup::Mismatch;
    const auto it = node->find(s.key);
    if (it == node->end()) return Lookup::Missing;
    node = &*it;
    if (s.index >= 0) {
      if (!node->is_array() || static_cast<std::size_t>(s.index) >= node->size()) return Lookup::Mismatch;
      node = &(*node)[static_cast<std::size_t>(s.index)];
    }
  }
  *out = node;
  return Lookup::Found;
}

void put(Json& section, std::string_view name, double value) {
  Json* node = &section;
  for (const Step& s : split_name(name)) {
    node = &(*node)[s.key];
    if (s.index >= 0) {
      if (!node->is_array()) *node = Json::array();
      while (node->size() <= static_cast<std::size_t>(s.index)) node->push_back(0.0);
      node = &(*node)[static_cast<std::size_t>(s.index)];
    }
  }
  *node = value;
}

std::string describe_type(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string (" + j.dump() + ")";
    case Json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    default: return "a number";
  }
}

bool expect(const Json& j, bool ok, const std::string& path, const char* expected,
            std::vector<param::FieldError>& errors) {
  if (!ok) errors.push_back({path, path + " is " + describe_type(j) + ", expected " + expected});
  return ok;
}

void read_number(const Json& obj, const char* key, const std::string& prefix, double& out,
                 std::vector<param::FieldError>& errors) {
  const auto it = obj.find(key);
  if (it == obj.end()) return;
  if (expect(*it, it->is_number(), prefix + key, "a number", errors)) out = it->get<double>();
}

void compare_shape(const Json& actual, const Json& shape, const std::string& path,
                   std::vector<param::FieldError>& errors) {
  if (shape.is_object()) {
    if (!actual.is_object()) {
      errors.push_back({path, path + " is " + describe_type(actual) + ", expected an object"});
      return;
    }
    for (auto it = actual.begin(); it != actual.end(); ++it) {
      const std::string child = path.empty() ? it.key() : path + "." + it.key();
      const auto s = shape.find(it.key());
      if (s == shape.end())
        errors.push_back({child, child + " is not a known field"});
      else
        compare_shape(it.value(), *s, child, errors);
    }
  } else if (shape.is_array()) {
    if (!actual.is_array()) {
      errors.push_back({path, path + " is " + describe_type(actual) + ", expected an array of " +
                                  std::to_string(shape.size()) + " numbers"});
      return;
    }
    if (actual.size() != shape.size()) {
      errors.push_back({path, path + " has " + std::to_string(actual.size()) + " values, expected " +
                                  std::to_string(shape.size())});
      return;
    }
    for (std::size_t i = 0; i < actual.size(); ++i)
      compare_shape(actual[i], shape[i], path + "[" + std::to_string(i) + "]", errors);
  } else if (!actual.is_number()) {
    errors.push_back({path, path + " is " + describe_type(actual) + ", expected a number"});
  }
}

}  // namespace pronk::preset::detail
