#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// Vertices of the polygon that stands for a coverage disk in GeoJSON.
inline constexpr int kGeoJsonDiskVertices = 64;

/// The plans as a GeoJSON FeatureCollection (RFC 7946). Each feature's property "feature" says
/// what it is: per feasible plan a LineString of its waypoints ("path": method, length, time,
/// and geodesic_length for a lon/lat scenario) and a Point per handover ("handover": method,
/// from and to station ids, kind "turning"/"non-turning"); Points "start" and "goal"; with
/// `disks`, a Polygon per station ("coverage": station id, radius in metres), the 64-gon
/// inscribed in its disk, counter-clockwise. Positions are [lon, lat] for a lon/lat scenario and planar
/// [x, y] metres otherwise; the top-level member "coordinates" says which ("lonlat"/"planar").
/// A lon/lat path or disk that crosses longitude 180 is cut there (RFC 7946 section 3.1.9): a
/// MultiLineString, a MultiPolygon of its two sides (docs/geodetic.md).
nlohmann::json plan_geojson(const Scenario& scenario, const std::vector<const PlanResult*>& plans, bool disks);

}  // namespace cellfly::core
