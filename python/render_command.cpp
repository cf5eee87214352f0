// pronk.render: `pronk render` from Python through the same app/render_job.h, with the
// GIL released while OSMesa renders.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <filesystem>
#include <optional>

#include "convert.h"
#include "errors.h"
#include "render_job.h"

namespace py = pybind11;

namespace pronk::python {
namespace {

std::string path_or_empty(const py::object& p) { return p.is_none() ? std::string() : path_string(p); }

py::dict render(const py::handle& preset_or_path, const py::object& out, const py::object& snapshot,
                const py::object& contact_sheet, double seconds, const std::string& size, int fps,
                const std::string& camera, std::optional<double> snapshot_time, bool forces, bool trails,
                bool overlay, bool shadows, bool standing, int msaa, int snapshot_msaa, int crf,
                const std::string& x264, int sheet_frames, int sheet_columns, bool quiet, const std::string& robot,
                int threads) {
  const PresetObject p = as_preset(preset_or_path);
  p.validate();
  app::RenderOptions o;
  o.preset = p.source;
  o.seconds = seconds;
  o.out = path_or_empty(out);
  o.snapshot = path_or_empty(snapshot);
  o.contact_sheet = path_or_empty(contact_sheet);
  o.size = size;
  o.fps = fps;
  o.camera = camera;
  o.snapshot_time_s = snapshot_time;
  o.forces = forces;
  o.trails = trails;
  o.no_overlay = !overlay;
  o.no_shadows = !shadows;
  o.standing = standing;
  o.msaa = msaa;
  o.snapshot_msaa = snapshot_msaa;
  o.crf = crf;
  o.x264_preset = x264;
  o.sheet_frames = sheet_frames;
  o.sheet_columns = sheet_columns;
  o.quiet = quiet;
  o.robot = robot;
  o.threads = threads;
  preset::Preset loaded = p.preset;
  // A preset without a name is titled by its file's name, as the CLI titles it.
  if (loaded.name.empty()) loaded.name = std::filesystem::path(p.source).stem().string();
  const std::atomic<bool> stop{false};
  app::RenderSummary s;
  {
    py::gil_scoped_release release;
    s = app::run_render(o, stop, &loaded);
  }
  py::dict d;
  d["frames"] = s.frames;
  d["width"] = s.width;
  d["height"] = s.height;
  d["snapshot_frame"] = s.snapshot_frame < 0 ? py::object(py::none()) : py::object(py::int_(s.snapshot_frame));
  d["wall_s"] = s.wall_s;
  d["simulation_s"] = s.simulation_s;
  return d;
}

}  // namespace

void register_render_command(py::module_& m) {
  const app::RenderOptions d;
  m.def("render", &render, py::arg("preset"), py::kw_only(), py::arg("out") = py::none(),
        py::arg("snapshot") = py::none(), py::arg("contact_sheet") = py::none(), py::arg("seconds") = d.seconds,
        py::arg("size") = d.size, py::arg("fps") = d.fps, py::arg("camera") = d.camera,
        py::arg("snapshot_time") = py::none(), py::arg("forces") = false, py::arg("trails") = false,
        py::arg("overlay") = true, py::arg("shadows") = true, py::arg("standing") = false, py::arg("msaa") = d.msaa,
        py::arg("snapshot_msaa") = d.snapshot_msaa, py::arg("crf") = d.crf, py::arg("x264") = d.x264_preset,
        py::arg("sheet_frames") = d.sheet_frames, py::arg("sheet_columns") = d.sheet_columns,
        py::arg("quiet") = true, py::arg("robot") = "", py::arg("threads") = d.threads,
        "Headless video (out=F.mp4), snapshot (snapshot=F.png) and contact sheet (contact_sheet=F.png) through "
        "OSMesa, as `pronk render` with the same options and checks. Returns {frames, width, height, "
        "snapshot_frame, wall_s, simulation_s}.");
}

}  // namespace pronk::python
