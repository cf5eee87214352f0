#include "errors.h"

#include "command/error.h"
#include "io/atomic_file.h"
#include "model/robot_model.h"
#include "optimize/cmaes.h"
#include "optimize/param_space.h"
#include "preset/preset.h"
#include "render/render_error.h"

namespace py = pybind11;

namespace pronk::python {
namespace {

// pronk.Error's type object, owned by the module (and by pybind11's registry).
PyObject* g_error_type = nullptr;

}  // namespace

void register_errors(py::module_& m) {
  auto& error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  error.doc() = "An error of pronk: a bad preset, parameter or option. The message is the CLI's.";
  g_error_type = error.ptr();
  // Every error pronk's C++ code reports to a user; anything else (a bug) keeps
  // pybind11's own translation.
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](const std::exception& e) { PyErr_SetString(g_error_type, e.what()); };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const preset::PresetError& e) {
      raise(e);
    } catch (const command::CommandError& e) {
      raise(e);
    } catch (const io::IoError& e) {
      raise(e);
    } catch (const render::RenderError& e) {
      raise(e);
    } catch (const optimize::ParamSpaceError& e) {
      raise(e);
    } catch (const optimize::CmaesError& e) {
      raise(e);
    } catch (const model::ModelError& e) {
      raise(e);
    }
  });
}

}  // namespace pronk::python
