// pronk.rollout and pronk.stress: `pronk eval` and `pronk stress` from Python, through the
// same command/ functions, with the GIL released while the robot runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "command/engine.h"
#include "command/eval.h"
#include "command/stress.h"
#include "convert.h"
#include "errors.h"
#include "rollout/trace.h"

namespace py = pybind11;

namespace pronk::python {
namespace {


// {column: array of one value per control tick}, at full precision.
py::dict trace_arrays(const rollout::TraceRecorder& trace) {
  py::dict out;
  const auto& columns = trace.columns();
  const auto& values = trace.values();
  const std::size_t rows = trace.rows(), n = columns.size();
  for (std::size_t c = 0; c < n; ++c) {
    py::array_t<double> a(static_cast<py::ssize_t>(rows));
    double* dst = a.mutable_data();
    for (std::size_t r = 0; r < rows; ++r) dst[r] = values[r * n + c];
    out[py::str(columns[c])] = a;
  }
  return out;
}

py::tuple rollout(const py::handle& preset_or_path, double seconds, const std::string& engine, bool noise, bool trace,
                  const std::string& robot) {
  PresetObject p = as_preset(preset_or_path);
  p.validate();
  command::apply_engine(engine, p.preset);
  const model::RobotModel model = robot_of(p, robot);
  rollout::TraceRecorder recorder;
  command::EvalRequest request{seconds, noise, {}, {}};
  if (trace) request.on_step = [&recorder](const rollout::Simulation& s) { recorder.record(s); };
  command::Evaluation e;
  {
    py::gil_scoped_release release;
    e = command::evaluate(model, p.preset, request);
  }
  py::object arrays = py::none();
  if (trace) arrays = trace_arrays(recorder);
  return py::make_tuple(to_python(command::eval_json(e)), arrays);
}

py::object stress(const py::handle& preset_or_path, double seconds, int seeds, int threads,
                  const std::vector<std::string>& only, const std::string& robot, double severity) {
  const PresetObject p = as_preset(preset_or_path);
  p.validate();
  const model::RobotModel model = robot_of(p, robot);
  const rollout::StressOptions options{seconds, seeds, threads, only, nullptr, severity};
  command::check_stress_options(options);
  command::stress_scenarios(p.preset.setup(), options, model.figures());   // an unknown --only name, before any roll-out
  rollout::StressReport r;
  {
    py::gil_scoped_release release;
    r = rollout::run_stress(model, p.preset.setup(), options);
  }
  return to_python(command::stress_json(p.source, r));
}

}  // namespace

void register_rollout_commands(py::module_& m) {
  m.def("rollout", &rollout, py::arg("preset"), py::kw_only(), py::arg("seconds") = 20.0,
        py::arg("engine") = "", py::arg("noise") = false, py::arg("trace") = false,
        py::arg("robot") = "",
        "One closed-loop roll-out, as `pronk eval`: returns (metrics, trace). metrics is the `pronk eval "
        "--json` document as a dict; trace (with trace=True, else None) is {column: numpy array} with one value "
        "per control tick, the columns of `pronk eval --trace` (docs/telemetry.md) at full precision.");
  m.def("stress", &stress, py::arg("preset"), py::kw_only(), py::arg("seconds") = 10.0, py::arg("seeds") = 5,
        py::arg("threads") = 0, py::arg("only") = std::vector<std::string>{}, py::arg("robot") = "",
        py::arg("severity") = 1.0,
        "The robustness suite, as `pronk stress`: returns the `pronk stress --json` document as a dict.");
}

}  // namespace pronk::python
