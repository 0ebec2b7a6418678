#include "cellfly/core/sequence_search_parameters.hpp"

namespace cellfly::core {

ParameterSpec branch_and_bound_parameter(bool default_value) {
  return ParameterSpec::on_off("branch_and_bound", default_value,
                               "branch and bound: prune partial sequences by a lower bound (off: enumerate every "
                               "sequence)")
      .with_flag("no-bound");
}

ParameterSpec max_sequences_parameter(std::size_t default_value) {
  return ParameterSpec::count("max_sequences", static_cast<long long>(default_value),
                              "cap on candidate sequences evaluated")
      .at_least(1);
}

ParameterSpec max_expansions_parameter(std::size_t default_value) {
  return ParameterSpec::count("max_expansions", static_cast<long long>(default_value),
                              "cap on partial sequences expanded")
      .at_least(1);
}

}  // namespace cellfly::core
