#include "cellfly/core/outage/outage_method.hpp"

#include "cellfly/core/outage/outage_planner.hpp"

namespace cellfly::core::outage {

MethodDescription outage_method() {
  const OutageSearchOptions d;
  MethodDescription m;
  m.name = "outage";
  m.summary =
      "exact shortest path that may leave the coverage within the scenario's outage limits "
      "(--max-outage, --total-outage): branch and bound over the outage graph, exact per-sequence solve";
  m.parameters = {
      ParameterSpec::on_off(
          "branch_and_bound", d.branch_and_bound,
          "branch and bound: prune partial sequences by a lower bound (off: enumerate every sequence)")
          .with_flag("no-bound"),
      ParameterSpec::count("max_sequences", static_cast<long long>(d.max_sequences),
                           "cap on candidate sequences evaluated")
          .at_least(1),
      ParameterSpec::count("max_expansions", static_cast<long long>(d.max_expansions),
                           "cap on partial sequences expanded")
          .at_least(1),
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
