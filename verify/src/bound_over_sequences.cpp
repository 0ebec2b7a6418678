#include "cellfly/verify/bound_over_sequences.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/paper/sequence_search.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::verify {

SequencesBound lower_bound_over_sequences(const core::Scenario& scenario, const SequencesBoundBudget& budget,
                                          const std::vector<std::vector<int>>& incumbents) {
  SequencesBound out;
  if (scenario.stations.size() > budget.max_stations) {
    out.note = "more than " + std::to_string(budget.max_stations) + " stations: no search over sequences";
    return out;
  }
  core::paper::SequenceSearchOptions options;
  options.branch_and_bound = true;
  options.optimum_floor = false;  // the floor is the union optimum itself, not a proved bound
  options.max_sequences = budget.max_sequences;
  options.max_expansions = budget.max_expansions;
  options.first_sequences = incumbents;
  core::paper::SequenceSearchResult search;
  try {
    const core::AssociationGraph graph(scenario);
    search = core::paper::search_sequences(scenario, graph, options);
  } catch (const core::LimitError& e) {
    out.note = std::string("the search over sequences reached its limit: ") + e.what();
    return out;
  }
  if (!search.found) {
    out.note = "no association sequence joins the start to the goal";
    return out;
  }
  double bound = search.pruned_bound;
  for (const core::paper::EvaluatedSequence& s : search.evaluated) {
    const core::SequenceProblem problem = core::make_sequence_problem(scenario, s.sequence);
    try {
      bound = std::min(bound, core::sequence_exact::solve_sequence_exactly(problem).lower_bound);
    } catch (const std::invalid_argument&) {
      // The sequence admits no path (its lenses do not meet): it bounds nothing.
    }
    ++out.sequences;
  }
  if (std::isfinite(bound)) out.lower_bound = bound;
  else out.note = "no sequence gave a finite bound";
  return out;
}

}  // namespace cellfly::verify
