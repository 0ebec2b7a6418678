#pragma once

#include <pybind11/pybind11.h>

#include "cellfly/core/planner_registry.hpp"

namespace cellfly::python {

/// The methods' parameters from keyword arguments, by their names in the method table
/// (core::method_descriptions(): the names of a campaign's "method_options" and of
/// `cellfly methods`), checked against their kinds and ranges as the command line checks its
/// flags. Throws std::invalid_argument (ValueError) on an unknown name, naming the known ones,
/// or on a bad value.
core::MethodParameters method_options(const pybind11::kwargs& options);

}  // namespace cellfly::python
