#pragma once
// The soc Python module (_soc), one file per area; each defines its init_* function.
// The docstrings written here are the only copy of the Python API's documentation:
// docs/python.md is generated from them (scripts/python_docs.py).
#include <pybind11/pybind11.h>

namespace soc::python {

void init_core(pybind11::module_& m);
void init_agents(pybind11::module_& m);
void init_envs(pybind11::module_& m);
void init_experiments(pybind11::module_& m);

}  // namespace soc::python
