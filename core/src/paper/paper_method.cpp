#include "cellfly/core/paper/paper_method.hpp"

#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/sequence_search_parameters.hpp"

namespace cellfly::core::paper {

MethodDescription paper_method() {
  const SequenceSearchOptions d;
  MethodDescription m;
  m.name = "paper";
  m.summary =
      "the paper's Algorithm 1 (Yang et al. 2021): sequence search with branch and bound, alternating "
      "handover iteration";
  m.parameters = {
      ParameterSpec::real("tolerance", d.iteration.tolerance, "relative stopping tolerance of the handover iteration")
          .above(0.0),
      ParameterSpec::count("max_iterations", d.iteration.max_iterations, "cap on sweeps per sequence").at_least(1),
      branch_and_bound_parameter(d.branch_and_bound),
      ParameterSpec::on_off("optimum_floor", d.optimum_floor,
                            "the union-optimum floor: bound sequences below by the union's optimum and seed its "
                            "sequence (off: prefix bounds alone)")
          .with_flag("no-optimum-floor"),
      max_sequences_parameter(d.max_sequences),
      max_expansions_parameter(d.max_expansions),
  };
  m.make = [](const MethodParameters& p) { return std::make_unique<PaperPlanner>(paper_search_options(p)); };
  return m;
}

SequenceSearchOptions paper_search_options(const MethodParameters& p) {
  SequenceSearchOptions s;
  s.iteration.tolerance = p.real("tolerance");
  s.iteration.max_iterations = static_cast<long>(p.count("max_iterations"));
  s.branch_and_bound = p.enabled("branch_and_bound");
  s.optimum_floor = p.enabled("optimum_floor");
  s.max_sequences = static_cast<std::size_t>(p.count("max_sequences"));
  s.max_expansions = static_cast<std::size_t>(p.count("max_expansions"));
  return s;
}

}  // namespace cellfly::core::paper
