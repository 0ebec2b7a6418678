#pragma once

#include <string>

#include "cellfly/core/geodetic/geodetic_projection.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// Turns a scenario whose points (stations, start, goal, queries) are [lon, lat] degrees into
/// one in the metres of a GeodeticProjection centred on them, kept in scenario.projection.
/// Throws ScenarioError "SOURCE: WHERE: what is wrong" for an invalid longitude or latitude or
/// a point farther than kMaxProjectionReach from the centre.
void project_lonlat_scenario(Scenario& scenario, const std::string& source);

/// One more [lon, lat] point in metres of `projection`, checked as project_lonlat_scenario
/// checks the scenario's. Throws ScenarioError "WHERE: what is wrong".
Vec2 checked_to_metres(const GeodeticProjection& projection, Vec2 lonlat, const std::string& where);

}  // namespace cellfly::core
