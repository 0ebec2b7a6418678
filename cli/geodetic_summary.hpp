#pragma once

#include <string>
#include <vector>

#include "cellfly/core/scenario.hpp"

namespace cellfly::cli {

/// For a lon/lat scenario, one line: the path's geodesic length and the projection it was
/// planned in; "" for a planar scenario or a path of fewer than two points.
std::string geodetic_summary(const core::Scenario& scenario, const std::vector<core::Vec2>& path);

/// A lon/lat scenario's trajectory file holds [lon, lat] waypoints: these in metres, checked
/// as the scenario's points are (a bad one throws core::ScenarioError naming `file`).
std::vector<core::Vec2> waypoints_in_metres(const core::Scenario& scenario, const std::vector<core::Vec2>& lonlat,
                                            const std::string& file);

}  // namespace cellfly::cli
