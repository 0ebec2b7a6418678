#include "cellfly/core/paper/paper_planner.hpp"

#include <chrono>

#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/outage_pieces.hpp"
#include "cellfly/core/path_result.hpp"
#include "paper_outage_plan.hpp"

namespace cellfly::core::paper {

namespace {

// The scenario moved so that the start is the origin. Every quantity the planner computes is
// translation invariant, but its rounding is not: far from the origin (UTM coordinates, 1e6 m)
// with small radii the dual bounds sum terms of size |x| to get a length, and their rounding
// error (a few ulp(|x|)) exceeds the pruning margin. Near the origin the error scales with
// the size of the instance instead. The shift itself is exact for points within a factor 2 of
// the start (Sterbenz), and the answer is shifted back, to within half an ulp of |x|.
Scenario in_local_frame(const Scenario& sc) {
  Scenario local = sc;
  for (Station& s : local.stations) s.position -= sc.start;
  local.goal -= sc.start;
  local.start = Vec2(0.0, 0.0);
  return local;
}

}  // namespace

PlanResult PaperPlanner::plan(const Scenario& scenario) {
  const auto t0 = std::chrono::steady_clock::now();
  last_search_ = {};
  if (scenario.outage.any() && !outage::outage_lengths(scenario).zero()) {
    PlanResult result = plan_paper_with_outage(scenario, options_);
    result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  }
  const Scenario local = in_local_frame(scenario);
  const AssociationGraph graph(local);
  const PlanStatus status = graph.feasibility();
  last_search_ = {};
  PlanResult result = infeasible_result(status, name());
  if (status == PlanStatus::Planned) {
    last_search_ = search_sequences(local, graph, options_);
    for (Vec2& p : last_search_.best.points) p += scenario.start;
    // The ends exactly as given, not start + (goal - start) rounded.
    last_search_.best.points.front() = scenario.start;
    last_search_.best.points.back() = scenario.goal;
    fill_path(result, scenario, last_search_.best_sequence, last_search_.best.points);
    result.stats.iterations = last_search_.best.iterations;
    result.stats.converged = last_search_.best.converged;
    result.stats.total_iterations = last_search_.total_iterations;
    result.stats.sequences_evaluated = static_cast<long>(last_search_.evaluated.size());
    result.stats.sequences_pruned = last_search_.pruned;
  }
  if (scenario.outage.any()) {  // limits of zero: today's answer, with its (empty) outage report
    result.outage = result.feasible()
                        ? outage_report(scenario.disks(), result.waypoints, scenario.uav.speed, scenario.outage)
                        : OutageReport{{}, 0.0, 0.0, scenario.outage.max_duration_s, scenario.outage.total_duration_s};
  }
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace cellfly::core::paper
