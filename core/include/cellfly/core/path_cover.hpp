#pragma once

#include <vector>

#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// The fewest stations whose disks, taken in order, cover a polyline from end to end: greedy
/// on arc length (keep the station that reaches furthest along the path from the current
/// point), which is optimal for covering a line by intervals. Consecutive stations overlap at
/// the point where one takes over. Empty when the polyline leaves the union of the disks.
std::vector<int> fewest_stations_along(const Scenario& scenario, const std::vector<Vec2>& polyline);

}  // namespace cellfly::core
