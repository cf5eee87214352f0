#include "preset_object.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <type_traits>

#include "convert.h"
#include "errors.h"

namespace py = pybind11;

namespace pronk::python {
namespace {

// A name the preset does not have: the loader's sentence for an unknown key.
[[noreturn]] void unknown(const PresetObject& p, const std::string& name) {
  throw preset::PresetError(p.source, {{name, name + " is not a known field"}});
}

// The field called `name`: where its value lives in the preset (nullptr: no such field)
// and a copy of its range (visit() hands ranges out as temporaries, so only a copy
// outlives the call).
template <class P>
struct Field {
  std::conditional_t<std::is_const_v<P>, const double*, double*> value = nullptr;
  param::Range range;
};

template <class P>
Field<P> find(P& preset, const std::string& name) {
  Field<P> out;
  preset.visit([&](std::string_view n, auto& v, const param::Range& r) {
    if (n == name && !out.value) {
      out.value = &v;
      out.range = r;
    }
  });
  return out;
}

}  // namespace

std::vector<std::string> PresetObject::names() const {
  std::vector<std::string> out;
  preset.visit([&](std::string_view n, const double&, const param::Range&) { out.emplace_back(n); });
  return out;
}

double PresetObject::get(const std::string& name) const {
  const auto f = find(preset, name);
  if (!f.value) unknown(*this, name);
  return *f.value;
}

void PresetObject::set(const std::string& name, double value) {
  const auto f = find(preset, name);
  if (!f.value) unknown(*this, name);
  if (!f.range.contains(value)) throw preset::PresetError(source, {param::out_of_range(name, value, f.range)});
  *f.value = value;
}

param::Range PresetObject::range(const std::string& name) const {
  const auto f = find(preset, name);
  if (!f.value) unknown(*this, name);
  return f.range;
}

void PresetObject::validate() const {
  if (auto errors = preset.validate(); !errors.empty()) throw preset::PresetError(source, std::move(errors));
}

PresetObject load_preset(const std::string& path) { return {preset::load(path), path}; }

void register_preset(py::module_& m) {
  py::class_<PresetObject>(m, "Preset",
                           "A preset's parameters by their file names: p['gait.duty_fore'] = 0.3. Values are "
                           "checked against their ranges as the preset loader checks them.")
      .def("__getitem__", &PresetObject::get, py::arg("name"))
      .def("__setitem__", &PresetObject::set, py::arg("name"), py::arg("value"))
      .def("__contains__",
           [](const PresetObject& p, const std::string& name) {
             const auto n = p.names();
             return std::find(n.begin(), n.end(), name) != n.end();
           })
      .def("__len__", [](const PresetObject& p) { return p.names().size(); })
      .def("__iter__", [](const PresetObject& p) { return py::iter(py::cast(p.names())); })
      .def("names", &PresetObject::names, "Every parameter's name, in the order of the preset file.")
      .def("keys", &PresetObject::names)
      .def("to_dict",
           [](const PresetObject& p) {
             py::dict d;
             p.preset.visit([&](std::string_view n, const double& v, const param::Range&) {
               d[py::str(std::string(n))] = v;
             });
             return d;
           },
           "{name: value} of every parameter.")
      .def("range",
           [](const PresetObject& p, const std::string& name) {
             const param::Range r = p.range(name);
             py::dict d;
             d["lower"] = r.lower;
             d["upper"] = r.upper;
             d["lower_open"] = r.lower_open;
             d["upper_open"] = r.upper_open;
             d["typical"] = py::make_tuple(r.typical_lower, r.typical_upper);
             d["text"] = r.to_string();
             return d;
           },
           py::arg("name"), "The valid set of a parameter and its typical interval (the default search box).")
      .def("validate", &PresetObject::validate,
           "Raises pronk.Error listing every range and cross-field problem, as loading the file would.")
      .def("save",
           [](const PresetObject& p, const py::object& path) {
             preset::save(p.preset, path_string(path));
           },
           py::arg("path"), "Writes the preset file atomically (a temporary file, then a rename).")
      .def("copy", [](const PresetObject& p) { return p; })
      .def("__copy__", [](const PresetObject& p) { return p; })
      .def("__deepcopy__", [](const PresetObject& p, py::dict) { return p; }, py::arg("memo"))
      .def("__eq__", [](const PresetObject& a, const PresetObject& b) { return a.preset == b.preset; })
      .def_property("name", [](const PresetObject& p) { return p.preset.name; },
                    [](PresetObject& p, const std::string& v) { p.preset.name = v; })
      .def_property("description", [](const PresetObject& p) { return p.preset.description; },
                    [](PresetObject& p, const std::string& v) { p.preset.description = v; })
      .def_readonly("source", &PresetObject::source, "The file it was loaded from (messages name it).")
      .def("to_json", [](const PresetObject& p) { return preset::to_json_text(p.preset); },
           "The preset file's text.")
      .def("__repr__", [](const PresetObject& p) {
        return "<pronk.Preset " + (p.preset.name.empty() ? p.source : p.preset.name) + " from " + p.source + ">";
      });

  m.def(
      "load_preset", [](const py::object& path) { return load_preset(path_string(path)); }, py::arg("path"),
      "Reads and validates a preset file (presets/*.json); raises pronk.Error with the CLI's message.");
}

}  // namespace pronk::python
