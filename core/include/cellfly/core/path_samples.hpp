#pragma once

#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// The UAV at one instant of a planned flight.
struct PathSample {
  double t = 0.0;  ///< seconds since take-off, at the cruise speed
  Vec2 point{0.0, 0.0};
  int station = -1;       ///< the serving station: the plan's association at this point
  double distance = 0.0;  ///< horizontal distance to it, m
};

/// The plan's path sampled every `dt` seconds at `speed` (m/s) from the start, then the goal as
/// the last sample (t = length / speed; a sample falling on it is not repeated). Leg n of the
/// path (waypoints n -> n+1) is served by sequence[n]; a handover point belongs to the leg it
/// starts. A plan whose waypoints are not one per handover is served by the station of least
/// power distance instead (docs/math.md section 1). Throws std::invalid_argument unless
/// dt > 0, speed > 0 and the plan is feasible, or when it would exceed 10,000,000 samples.
std::vector<PathSample> sample_path(const Scenario& scenario, const PlanResult& plan, double speed, double dt);

}  // namespace cellfly::core
