// pronk.optimize: `pronk optimize`'s search from Python. The settings and the best preset
// come from command/optimize.h as the CLI's do; instead of progress lines, history CSV and
// checkpoints, a Python callback sees each generation and may stop the run.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "command/optimize.h"
#include "command/robot.h"
#include "optimize/history_csv.h"
#include "convert.h"
#include "errors.h"

namespace py = pybind11;

namespace pronk::python {
namespace {

py::dict report_dict(const optimize::GenerationReport& r) {
  py::dict d;
  d["generation"] = r.generation;
  d["evaluations"] = r.evaluations;
  d["budget"] = r.budget;
  d["stage"] = r.stage;
  d["best_cost"] = r.best_cost;
  d["generation_best"] = r.generation_best;
  d["median_cost"] = r.median_cost;
  d["success_fraction"] = r.success_fraction;
  d["sigma"] = r.sigma;
  d["evaluations_per_s"] = r.evaluations_per_s;
  d["eta_s"] = r.eta_s;
  d["finished"] = r.finished;
  d["stop"] = optimize::to_string(r.stop);
  return d;
}

template <class T, class F>
py::array_t<T> column(const std::vector<optimize::RolloutRecord>& h, F&& f) {
  py::array_t<T> a(static_cast<py::ssize_t>(h.size()));
  T* dst = a.mutable_data();
  for (std::size_t i = 0; i < h.size(); ++i) dst[i] = f(h[i]);
  return a;
}

// The columns of `pronk optimize --history` (one entry per roll-out) as arrays.
py::dict history_arrays(const optimize::GaitOptimizer& opt) {
  const auto& h = opt.history();
  py::dict d;
  d["evaluation"] = column<int>(h, [](const auto& r) { return r.evaluation; });
  d["generation"] = column<int>(h, [](const auto& r) { return r.generation; });
  d["stage"] = column<int>(h, [](const auto& r) { return r.stage; });
  d["cost"] = column<double>(h, [](const auto& r) { return r.cost.total; });
  d["fell"] = column<bool>(h, [](const auto& r) { return r.fell; });
  d["flight_fraction"] = column<double>(h, [](const auto& r) { return r.flight_fraction; });
  d["mean_speed_mps"] = column<double>(h, [](const auto& r) { return r.mean_speed_mps; });
  // The history CSV's term columns (a term a record lacks is 0 there too).
  for (const std::string& name : optimize::history_term_names())
    d[py::str("term." + name)] = column<double>(h, [&name](const auto& r) {
      const auto it = r.cost.terms.find(name);
      return it == r.cost.terms.end() ? 0.0 : it->second;
    });
  const auto names = opt.space().free_names();
  for (std::size_t k = 0; k < names.size(); ++k)
    d[py::str(names[k])] = column<double>(h, [k](const auto& r) { return r.x[static_cast<Eigen::Index>(k)]; });
  return d;
}

py::dict optimize_preset(const py::handle& preset_or_path, int evals, double seconds, long long seed,
                         const std::vector<std::string>& free, int threads, const py::object& callback,
                         const std::string& robot) {
  const PresetObject start = as_preset(preset_or_path);
  start.validate();
  const optimize::OptimizationSettings settings =
      command::optimize_settings(start.preset, start.source, {free, evals, seed, seconds});
  const model::RobotModel model = robot_of(start, robot);
  std::unique_ptr<optimize::GaitOptimizer> opt;
  double start_cost = 0.0;
  bool stopped = false;
  {
    py::gil_scoped_release release;
    opt = std::make_unique<optimize::GaitOptimizer>(model, start.preset.setup(), settings, threads);
    start_cost = opt->start_cost().total;
    while (!opt->finished() && !stopped) {
      const optimize::GenerationReport r = opt->step();
      // Python runs between generations only: Ctrl-C and the callback stop the search
      // there, as Ctrl-C does `pronk optimize`.
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!callback.is_none()) {
        const py::object answer = callback(report_dict(r));
        if (!answer.is_none()) {
          const int truth = PyObject_IsTrue(answer.ptr());
          if (truth < 0) throw py::error_already_set();
          stopped = truth == 0;
        }
      }
    }
  }
  PresetObject best{command::best_preset(start.preset, start.source, settings, *opt, start_cost, PRONK_VERSION),
                    "optimized from " + start.source};
  if (!robot.empty()) best.preset.robot = command::robot_field_for(model.source_dir(), start.source);
  py::dict out;
  out["preset"] = best;
  out["best_cost"] = opt->best_cost();
  out["start_cost"] = start_cost;
  out["evaluations"] = opt->last_report().evaluations;
  out["generations"] = opt->last_report().generation;
  out["stopped_by_callback"] = stopped;
  out["stop"] = optimize::to_string(opt->last_report().stop);
  out["free"] = opt->space().free_names();
  out["history"] = history_arrays(*opt);
  return out;
}

}  // namespace

void register_optimize_command(py::module_& m) {
  m.def("optimize", &optimize_preset, py::arg("preset"), py::kw_only(), py::arg("evals") = 0,
        py::arg("seconds") = 0.0, py::arg("seed") = -1, py::arg("free") = std::vector<std::string>{},
        py::arg("threads") = 0, py::arg("callback") = py::none(), py::arg("robot") = "",
        "CMA-ES on the preset's free parameters, as `pronk optimize` (evals, seconds, seed: 0 or -1 keep the "
        "preset's; free: 'NAME' or 'NAME=LO,HI' entries replacing the preset's set). callback(report), if given, "
        "is called after every generation with a dict (generation, evaluations, budget, best_cost, median_cost, "
        "sigma, ...); returning False stops the search there, raising stops it and propagates. Returns a dict: "
        "preset (the best, a pronk.Preset as pronk optimize would write it), best_cost, start_cost, evaluations, "
        "generations, stopped_by_callback, stop, free, history ({column: array}, one entry per roll-out, the "
        "columns of --history).");
}

}  // namespace pronk::python
