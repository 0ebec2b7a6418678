#include "cellfly/core/outage/outage_planner.hpp"

#include <chrono>

#include "cellfly/core/outage_pieces.hpp"
#include "cellfly/core/path_result.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/geometry/disk_index.hpp"

namespace cellfly::core::outage {

OutageLengths outage_lengths(const Scenario& scenario) {
  OutageLengths l;
  const OutageLimits& o = scenario.outage;
  if (!o.any()) {
    l.max_piece = 0.0;
    return l;
  }
  if (o.max_duration_s) l.max_piece = *o.max_duration_s * scenario.uav.speed;
  if (o.total_duration_s) l.total = *o.total_duration_s * scenario.uav.speed;
  return l;
}

namespace {

// x_0..x_M without the repeated points of outages not taken (u_k == v_k).
std::vector<Vec2> without_repeats(const std::vector<Vec2>& points) {
  std::vector<Vec2> out;
  for (const Vec2& p : points) {
    if (out.empty() || !(p == out.back())) out.push_back(p);
  }
  if (out.size() == 1) out.push_back(out.front());
  return out;
}

}  // namespace

PlanResult outage_plan_result(const Scenario& scenario, const std::vector<int>& sequence, const std::vector<Vec2>& x,
                              const std::string& method) {
  PlanResult result;
  result.method = method;
  result.status = PlanStatus::Planned;
  result.sequence = sequence;
  result.waypoints = without_repeats(x);
  result.length = polyline_length(result.waypoints);
  result.time = result.length / scenario.uav.speed;
  // One handover per change of station, at the point u_k where the UAV leaves the station it
  // was served by; its kind from the path's turn there (Proposition 1's test).
  for (std::size_t k = 1; k < sequence.size(); ++k) {
    const Vec2& before = x[2 * k - 2];
    const Vec2& after = x[2 * k - 1] == x[2 * k] ? x[2 * k + 1] : x[2 * k];
    const HandoverKind kind = classify_handovers({before, x[2 * k - 1], after}).front();
    result.handovers.push_back({x[2 * k - 1], sequence[k - 1], sequence[k], kind});
  }
  result.outage = outage_report(scenario.disks(), result.waypoints, scenario.uav.speed, scenario.outage);
  return result;
}

PlanResult OutagePlanner::plan(const Scenario& scenario) {
  const auto t0 = std::chrono::steady_clock::now();
  const geometry::DiskIndex index(scenario.disks());
  PlanResult result;
  OutageSearchOptions options = options_;
  options.limits = outage_lengths(scenario);
  if (!index.covers(scenario.start)) {
    result = infeasible_result(PlanStatus::StartUncovered, name());
  } else if (!index.covers(scenario.goal)) {
    result = infeasible_result(PlanStatus::GoalUncovered, name());
  } else {
    const OutageSearchResult found = search_outage_sequences(scenario, options);
    if (!found.found) {
      result = infeasible_result(PlanStatus::Disconnected, name());
    } else {
      result = outage_plan_result(scenario, found.sequence, found.best.points, name());
      result.stats.sequences_evaluated = found.evaluated;
      result.stats.sequences_pruned = found.pruned;
      result.stats.converged = found.best.certified;
    }
  }
  if (!result.feasible()) {
    result.outage = OutageReport{{}, 0.0, 0.0, scenario.outage.max_duration_s, scenario.outage.total_duration_s};
  }
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace cellfly::core::outage
