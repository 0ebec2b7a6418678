#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cellfly/core/path_samples.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// Longitude and latitude (degrees) of a point in the scenario's planar coordinates, for a
/// scenario given in lon/lat; an empty function (planar scenarios) leaves the columns empty.
using LonLatOf = std::function<std::array<double, 2>(const Vec2&)>;

/// The samples as CSV with the header `t,x,y,lon,lat,serving_station,distance_m,snr_db,margin_db`:
/// snr_db is the serving station's LinkBudget::snr_db at that distance and margin_db = snr_db -
/// snr_min_db (both empty when the station's radius was given without a link budget).
std::string timeseries_csv(const Scenario& scenario, const std::vector<PathSample>& samples,
                           const LonLatOf& lonlat = {});

}  // namespace cellfly::core
