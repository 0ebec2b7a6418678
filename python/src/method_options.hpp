#pragma once

#include <pybind11/pybind11.h>

#include "cellfly/core/planner_registry.hpp"

namespace cellfly::python {

/// The methods' parameters from keyword arguments, by the names of a campaign's
/// "method_options" (tolerance, max_iterations, branch_and_bound, optimum_floor, max_sequences,
/// max_expansions, quantisation, global_search), checked as the command line checks its
/// options. Throws std::invalid_argument (ValueError) on an unknown name, naming the known ones,
/// or on a bad value.
core::MethodOptions method_options(const pybind11::kwargs& options);

}  // namespace cellfly::python
