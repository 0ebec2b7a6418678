#include "cellfly/core/outage/outage_method.hpp"

#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/sequence_search_parameters.hpp"

namespace cellfly::core::outage {

MethodDescription outage_method() {
  const OutageSearchOptions d;
  MethodDescription m;
  m.name = "outage";
  m.summary =
      "exact shortest path that may leave the coverage within the scenario's outage limits "
      "(--max-outage, --total-outage): branch and bound over the outage graph, exact per-sequence solve";
  m.parameters = {
      branch_and_bound_parameter(d.branch_and_bound),
      max_sequences_parameter(d.max_sequences),
      max_expansions_parameter(d.max_expansions),
  };
  m.make = [](const MethodParameters& p) { return std::make_unique<OutagePlanner>(outage_search_options(p)); };
  return m;
}

OutageSearchOptions outage_search_options(const MethodParameters& p) {
  OutageSearchOptions s;
  s.branch_and_bound = p.enabled("branch_and_bound");
  s.max_sequences = static_cast<std::size_t>(p.count("max_sequences"));
  s.max_expansions = static_cast<std::size_t>(p.count("max_expansions"));
  return s;
}

}  // namespace cellfly::core::outage
