#pragma once
// pronk.Preset: a preset as Python edits it. Parameters go by their file names
// ("gait.duty_fore"); a value is checked against its range as the file loader checks it,
// and the whole preset (cross-field conditions) before a roll-out or a save.
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "preset/preset.h"

namespace pronk::python {

struct PresetObject {
  preset::Preset preset;
  std::string source;   // the file it came from (or what made it): messages name it

  std::vector<std::string> names() const;
  double get(const std::string& name) const;
  // Throws preset::PresetError, as the loader would for this value in the file.
  void set(const std::string& name, double value);
  param::Range range(const std::string& name) const;
  // Throws preset::PresetError listing every problem, as loading the saved file would.
  void validate() const;
};

PresetObject load_preset(const std::string& path);

void register_preset(pybind11::module_& m);

}  // namespace pronk::python
