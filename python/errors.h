#pragma once
// pronk.Error: every error of the module, with the message the CLI prints after
// "pronk <command>: " (a preset's file and field, an option and its range).
#include <pybind11/pybind11.h>

namespace pronk::python {

// Registers pronk.Error (a RuntimeError) and the translation of pronk's C++ errors to it.
void register_errors(pybind11::module_& m);

// Raises pronk.Error with `message` (from C++: throw Error(message)).
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace pronk::python
