// The Python module `pronk` (docs/python.md): a thin layer over core/command/ and
// app/render_job.h, so that a preset, a roll-out's metrics and an error read the same
// from Python as from the CLI.
#include <pybind11/pybind11.h>

#include <filesystem>
#include <optional>

#include "command/robot.h"
#include "convert.h"
#include "errors.h"
#include "preset_object.h"

namespace py = pybind11;

namespace pronk::python {

void register_rollout_commands(py::module_& m);
void register_optimize_command(py::module_& m);
void register_render_command(py::module_& m);

model::RobotModel robot_of(const PresetObject& p, const std::string& robot) {
  return command::load_robot_for(robot, p.preset, p.source);
}

PresetObject as_preset(const py::handle& preset_or_path) {
  if (py::isinstance<PresetObject>(preset_or_path)) return preset_or_path.cast<PresetObject>();
  return load_preset(path_string(preset_or_path));
}

}  // namespace pronk::python

PYBIND11_MODULE(pronk, m) {
  m.doc() = "pronk: quadruped gaits of StarlETH in simulation (presets, roll-outs, stress suite, CMA-ES, rendering)";
  m.attr("__version__") = PRONK_VERSION;
  m.attr("PRESETS_DIR") = (std::filesystem::path(PRONK_SOURCE_DIR) / "presets").string();
  pronk::python::register_errors(m);
  pronk::python::register_preset(m);
  pronk::python::register_rollout_commands(m);
  pronk::python::register_optimize_command(m);
  pronk::python::register_render_command(m);
}
