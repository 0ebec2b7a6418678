#include "method_options.hpp"

#include <string>

#include "cellfly/core/method_description.hpp"

namespace py = pybind11;

namespace cellfly::python {

namespace {

// A Python value as the kind of value the parameter takes; a value of another kind is passed on
// as its repr, which MethodParameters::set refuses with the parameter's own message.
core::ParameterValue parameter_value(const core::ParameterSpec& spec, const py::handle& v) {
  const bool is_bool = py::isinstance<py::bool_>(v) ||
                       (py::hasattr(v, "dtype") && py::str(v.attr("dtype")).cast<std::string>() == "bool");
  switch (spec.kind) {
    case core::ParameterKind::Switch:
      if (is_bool) return v.cast<bool>();
      break;
    case core::ParameterKind::Count:
      if (!is_bool && py::hasattr(v, "__index__")) return py::int_(v.attr("__index__")()).cast<long long>();
      break;
    case core::ParameterKind::Real:
      if (!is_bool && !py::isinstance<py::str>(v) && py::hasattr(v, "__float__")) return v.cast<double>();
      break;
    case core::ParameterKind::Choice:
      if (py::isinstance<py::str>(v)) return v.cast<std::string>();
      break;
  }
  return py::repr(v).cast<std::string>();
}

}  // namespace

core::MethodParameters method_options(const py::kwargs& options) {
  core::MethodParameters parameters;
  for (const auto& [key, value] : options) {
    const std::string name = key.cast<std::string>();
    const core::ParameterSpec* spec = core::find_parameter(name);
    // An unknown name: set() names the known ones, with a "did you mean".
    parameters.set(name, spec != nullptr ? parameter_value(*spec, value) : core::ParameterValue(false));
  }
  return parameters;
}

}  // namespace cellfly::python
