#include "paper_outage_plan.hpp"

#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/outage/outage_search.hpp"
#include "cellfly/core/paper/outage_alternating_iteration.hpp"
#include "cellfly/core/path_result.hpp"
#include "cellfly/geometry/disk_index.hpp"

namespace cellfly::core::paper {

PlanResult plan_paper_with_outage(const Scenario& scenario, const SequenceSearchOptions& options) {
  const geometry::DiskIndex index(scenario.disks());
  PlanResult result;
  outage::OutageSearchOptions search;
  search.limits = outage::outage_lengths(scenario);
  search.branch_and_bound = options.branch_and_bound;
  search.max_sequences = options.max_sequences;
  search.max_expansions = options.max_expansions;
  if (!index.covers(scenario.start)) {
    result = infeasible_result(PlanStatus::StartUncovered, "paper");
  } else if (!index.covers(scenario.goal)) {
    result = infeasible_result(PlanStatus::GoalUncovered, "paper");
  } else {
    const outage::OutageSearchResult found = outage::search_outage_sequences(scenario, search);
    if (!found.found) {
      result = infeasible_result(PlanStatus::Disconnected, "paper");
    } else {
      const outage::OutageSequenceProblem problem =
          outage::make_outage_problem(scenario, found.sequence, search.limits);
      const OutageAlternatingResult path = alternate_outage_pairs(problem, options.iteration);
      result = outage::outage_plan_result(scenario, found.sequence, path.points, "paper");
      result.stats.iterations = path.iterations;
      result.stats.total_iterations = path.iterations;
      result.stats.converged = path.converged;
      result.stats.sequences_evaluated = found.evaluated;
      result.stats.sequences_pruned = found.pruned;
    }
  }
  if (!result.feasible()) {
    result.outage = OutageReport{{}, 0.0, 0.0, scenario.outage.max_duration_s, scenario.outage.total_duration_s};
  }
  return result;
}

}  // namespace cellfly::core::paper
