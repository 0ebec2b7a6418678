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

/// Moves each handover point u_n (n = 1..N-1) that lies outside one of its two serving disks
/// (stations sequence[n-1] and sequence[n], indexed into `disks`), as decided exactly on its
/// doubles: to the disks' touching point where they are tangent and it is a double, else by
/// radial pulls into each disk in turn to a margin of a few ulps, else by the
/// least of the steps 2^-52, 2^-51, ... 2^-16 of the way toward the middle of the disks' common
/// stretch of the centre line that puts it in both (a thin lens's corner is a sharp wedge).
/// No point moves further than the slack of the larger disk (tolerance.hpp): a point further
/// out is left for the callers' checks. Start and goal stay as given. Returns how many points
/// no such move places (two disks tangent at a point that is not a double, or a point too far
/// out): those keep their place.
/// Least: every move is the least of those tried (ulps). Fast: a point not clearly inside
/// both disks in double arithmetic is first pulled 2e-13 of a radius inside each circle, which
/// needs no exact arithmetic, and where that fails it skips the ulp pulls for the walk (for
/// `global`, whose paths bend at hundreds of corners, many at the tips of thin lenses).
enum class NudgeStep { Least, Fast };
int nudge_into_serving_disks(std::vector<Vec2>& points, const std::vector<int>& sequence,
                             const std::vector<Disk>& disks, NudgeStep step = NudgeStep::Least);

/// A PlanResult for an infeasible scenario.
PlanResult infeasible_result(PlanStatus status, const std::string& method);

}  // namespace cellfly::core
