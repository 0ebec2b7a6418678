#pragma once

#include <vector>

#include "cellfly/geometry/disk_index.hpp"
#include "cellfly/geometry/vec2.hpp"

namespace cellfly::core {

using geometry::Vec2;

/// A path in association form: stations b_1..b_N and points u_0..u_N (start, handover points,
/// goal) with leg n (u_{n-1} -> u_n) inside disk b_n.
struct AssociatedPath {
  std::vector<int> sequence;
  std::vector<Vec2> points;
};

/// The nearest-station association along a polyline that lies in the union of the indexed
/// disks: the UAV is served by the station of least power distance |x - g|^2 - R^2 (the
/// Euclidean nearest one when radii are equal), ties broken by the direction of travel.
/// Handover points are where that station changes. A served stretch lies in its station's
/// disk, so bends inside one stretch are replaced by the chord (no longer, still covered),
/// and a station served twice keeps only its first visit, joined by a chord to its last.
/// For a shortest path both changes are void. A zero-length polyline gives one station.
AssociatedPath associate_nearest_stations(const geometry::DiskIndex& index, const std::vector<Vec2>& polyline);

}  // namespace cellfly::core
