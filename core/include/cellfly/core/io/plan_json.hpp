#pragma once

#include <nlohmann/json.hpp>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// [x, y]
nlohmann::json to_json(const Vec2& p);

/// {"definition": PROJ string, "centre": [lon, lat]}
nlohmann::json projection_to_json(const GeodeticProjection& projection);
/// The stations' resolved coverage radii, in station order (m).
nlohmann::json radii_to_json(const Scenario& scenario);

/// The plan as the CLI's JSON object: feasible, reason, length, time, sequence, waypoints,
/// handovers, iterations, sequences_evaluated, method, and the rest of the statistics. For a
/// lon/lat scenario also coordinates ("lonlat"), projection, waypoints_lonlat,
/// handovers[].lonlat and geodesic_length (metres on the WGS84 ellipsoid).
nlohmann::json plan_to_json(const PlanResult& result, const Scenario& scenario);

}  // namespace cellfly::core
