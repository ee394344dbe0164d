#include <stdexcept>

#include "bindings.hpp"
#include "soc/core/error.hpp"
#include "soc/version.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_soc, m) {
  m.doc() = "soc: sense of control. Frustration-regulated exploration and learning (Grzyb et al. 2011).";
  m.attr("__version__") = soc::kVersion;
  // Configuration errors of the C++ core, and invalid parameters of its constructors, are one
  // Python exception: soc.ConfigError, a ValueError, with the core's message (it names the key).
  static py::exception<soc::ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  config_error.attr("__doc__") =
      "A configuration or parameter error (a ValueError); the message names the key or parameter and the place.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const soc::ConfigError& e) {
      config_error(e.what());
    } catch (const std::invalid_argument& e) {
      config_error(e.what());
    }
  });
  soc::python::init_core(m);
  soc::python::init_agents(m);
  soc::python::init_envs(m);
  soc::python::init_experiments(m);
}
