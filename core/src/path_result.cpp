#include "cellfly/core/path_result.hpp"

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core {

std::vector<HandoverKind> classify_handovers(const std::vector<Vec2>& points) {
  std::vector<HandoverKind> kinds;
  if (points.size() < 3) return kinds;
  kinds.reserve(points.size() - 2);
  for (std::size_t n = 1; n + 1 < points.size(); ++n) {
    const double a = (points[n] - points[n - 1]).norm();
    const double b = (points[n + 1] - points[n]).norm();
    const double chord = (points[n + 1] - points[n - 1]).norm();
    const double detour = a + b - chord;
    kinds.push_back(detour <= 1e-9 * (a + b) + 1e-12 ? HandoverKind::NonTurning : HandoverKind::Turning);
  }
  return kinds;
}

void fill_path(PlanResult& result, const Scenario& scenario, const std::vector<int>& sequence,
               const std::vector<Vec2>& points) {
  result.status = PlanStatus::Planned;
  result.sequence = sequence;
  result.waypoints = points;
  result.length = polyline_length(points);
  result.time = result.length / scenario.uav.speed;
  result.handovers.clear();
  const std::vector<HandoverKind> kinds = classify_handovers(points);
  for (std::size_t n = 0; n + 1 < sequence.size() && n < kinds.size(); ++n) {
    result.handovers.push_back({points[n + 1], sequence[n], sequence[n + 1], kinds[n]});
  }
}

PlanResult infeasible_result(PlanStatus status, const std::string& method) {
  PlanResult r;
  r.status = status;
  r.method = method;
  return r;
}

}  // namespace cellfly::core
