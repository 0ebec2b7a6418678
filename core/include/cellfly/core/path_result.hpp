#pragma once

#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// Proposition 1 kind of each interior point of a path u_0..u_N, decided by collinearity
/// with its neighbours: non-turning when the detour |a-u| + |u-b| - |a-b| is below
/// 1e-9 of the local length (zero-length legs count as non-turning).
std::vector<HandoverKind> classify_handovers(const std::vector<Vec2>& points);

/// Fills a PlanResult's path fields (sequence, waypoints, handovers, length, time at the
/// UAV's cruise speed) from an association sequence and its points u_0..u_N.
void fill_path(PlanResult& result, const Scenario& scenario, const std::vector<int>& sequence,
               const std::vector<Vec2>& points);

/// A PlanResult for an infeasible scenario.
PlanResult infeasible_result(PlanStatus status, const std::string& method);

}  // namespace cellfly::core
