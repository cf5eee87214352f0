#pragma once
// What the module hands to Python: a --json document as the dict json.loads makes of the
// CLI's output (so the two are equal by construction), and the robot everything rolls out.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include <string>

#include "model/robot_model.h"
#include "preset_object.h"

namespace pronk::python {

inline pybind11::object to_python(const nlohmann::ordered_json& j) {
  return pybind11::module_::import("json").attr("loads")(j.dump());
}

// The robot a call runs: its robot= keyword (a folder or a shipped robot's name), else the
// preset's "robot" field, else StarlETH; the CLI's rule (command/robot.h).
model::RobotModel robot_of(const PresetObject& preset, const std::string& robot);

// A file name given as str or os.PathLike (pathlib.Path); anything else raises TypeError,
// as open() would.
inline std::string path_string(const pybind11::handle& path) {
  return pybind11::str(pybind11::module_::import("os").attr("fspath")(path));
}

// A pronk.Preset, or the path of a preset file (str or os.PathLike) loaded as the CLI does.
PresetObject as_preset(const pybind11::handle& preset_or_path);

}  // namespace pronk::python
