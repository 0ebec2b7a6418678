#include "cellfly/core/paper/paper_planner.hpp"

#include <chrono>

#include "cellfly/core/path_result.hpp"

namespace cellfly::core::paper {

PlanResult PaperPlanner::plan(const Scenario& scenario) {
  const auto t0 = std::chrono::steady_clock::now();
  const AssociationGraph graph(scenario);
  const PlanStatus status = graph.feasibility();
  last_search_ = {};
  PlanResult result = infeasible_result(status, name());
  if (status == PlanStatus::Planned) {
    last_search_ = search_sequences(scenario, graph, options_);
    fill_path(result, scenario, last_search_.best_sequence, last_search_.best.points);
    result.stats.iterations = last_search_.best.iterations;
    result.stats.converged = last_search_.best.converged;
    result.stats.total_iterations = last_search_.total_iterations;
    result.stats.sequences_evaluated = static_cast<long>(last_search_.evaluated.size());
    result.stats.sequences_pruned = last_search_.pruned;
  }
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace cellfly::core::paper
