#include "cellfly/verify/bound_over_sequences.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/paper/sequence_search.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/geometry/length_bounds.hpp"

namespace cellfly::verify {

std::vector<int> stations_within_reach(const core::Scenario& scenario, double reach) {
  std::vector<int> kept;
  for (std::size_t i = 0; i < scenario.stations.size(); ++i) {
    const core::Station& st = scenario.stations[i];
    // |x - s| + |x - t| >= |c - s| + |c - t| - 2 r for x in the disk; the sum is bounded below
    // with directed rounding, 2 r is exact, and the difference is rounded down.
    const std::array<core::Vec2, 3> via{scenario.start, st.position, scenario.goal};
    const double least = std::nextafter(geometry::polyline_length_bounds(via)[0] - 2.0 * st.radius,
                                        -std::numeric_limits<double>::infinity());
    if (!(least > reach)) kept.push_back(static_cast<int>(i));
  }
  return kept;
}

SequencesBound lower_bound_over_sequences(const core::Scenario& full, const SequencesBoundBudget& budget,
                                          const std::vector<std::vector<int>>& full_incumbents,
                                          std::optional<double> upper_bound) {
  SequencesBound out;
  core::Scenario scenario = full;
  std::vector<std::vector<int>> incumbents = full_incumbents;
  if (upper_bound) {
    const std::vector<int> kept = stations_within_reach(full, *upper_bound);
    std::vector<int> renumbered(full.stations.size(), -1);
    scenario.stations.clear();
    for (int k : kept) {
      renumbered[static_cast<std::size_t>(k)] = static_cast<int>(scenario.stations.size());
      scenario.stations.push_back(full.stations[static_cast<std::size_t>(k)]);
    }
    incumbents.clear();
    for (const std::vector<int>& seq : full_incumbents) {
      std::vector<int> mapped;
      for (int k : seq) {
        if (k < 0 || static_cast<std::size_t>(k) >= renumbered.size() || renumbered[static_cast<std::size_t>(k)] < 0)
          break;
        mapped.push_back(renumbered[static_cast<std::size_t>(k)]);
      }
      if (mapped.size() == seq.size()) incumbents.push_back(std::move(mapped));
    }
  }
  out.stations = scenario.stations.size();
  if (scenario.stations.size() > budget.max_stations) {
    out.note = "more than " + std::to_string(budget.max_stations) + " stations" +
               (upper_bound ? " within reach of a path as short as the upper bound (" +
                                  std::to_string(scenario.stations.size()) + ")"
                            : std::string()) +
               ": no search over sequences";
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
  if (std::isfinite(bound))
    out.lower_bound = bound;
  else
    out.note = "no sequence gave a finite bound";
  return out;
}

}  // namespace cellfly::verify
