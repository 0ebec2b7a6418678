// The extension module cellfly._cellfly; the package cellfly (python/cellfly) re-exports it.

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "cellfly/core/scenario_error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_cellfly, m) {
  m.doc() = "cellfly: shortest UAV paths inside the coverage of ground base stations (Yang et al. 2021)";
  m.attr("__version__") = CELLFLY_VERSION;
  py::register_exception<cellfly::core::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  py::register_exception<cellfly::core::LimitError>(m, "LimitError", PyExc_RuntimeError);
  cellfly::python::bind_scenario(m);
  cellfly::python::bind_plan(m);
  cellfly::python::bind_global_network(m);
  cellfly::python::bind_verify(m);
  cellfly::python::bind_campaign(m);
}
