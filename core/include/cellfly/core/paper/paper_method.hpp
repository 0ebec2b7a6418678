#pragma once

#include "cellfly/core/method_description.hpp"
#include "cellfly/core/paper/sequence_search.hpp"

namespace cellfly::core::paper {

/// "paper": the paper's Algorithm 1 and its parameters.
[[nodiscard]] MethodDescription paper_method();

/// The search settings the paper method's parameters give.
[[nodiscard]] SequenceSearchOptions paper_search_options(const MethodParameters& parameters);

}  // namespace cellfly::core::paper
