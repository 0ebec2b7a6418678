#pragma once

#include <cstddef>

#include "cellfly/core/method_parameters.hpp"

namespace cellfly::core {

// The parameters every branch-and-bound search over association sequences has (the paper
// method's and the outage method's), described once: methods that share a parameter must
// describe it identically (method_descriptions() checks).
[[nodiscard]] ParameterSpec branch_and_bound_parameter(bool default_value);
[[nodiscard]] ParameterSpec max_sequences_parameter(std::size_t default_value);
[[nodiscard]] ParameterSpec max_expansions_parameter(std::size_t default_value);

}  // namespace cellfly::core
