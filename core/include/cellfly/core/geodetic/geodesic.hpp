#pragma once

#include <vector>

#include "cellfly/geometry/vec2.hpp"

namespace cellfly::core {

using geometry::Vec2;

/// Length of the shortest path on the WGS84 ellipsoid between two [lon, lat] points (degrees),
/// metres (PROJ's geod_inverse, Karney's algorithm).
double geodesic_distance(Vec2 a, Vec2 b);

/// The [lon, lat] point `metres` along the geodesic from `from` at `azimuth_deg` (clockwise from
/// north), PROJ's geod_direct.
Vec2 geodesic_destination(Vec2 from, double azimuth_deg, double metres);

/// The sum of geodesic_distance over consecutive [lon, lat] points.
double geodesic_length(const std::vector<Vec2>& lonlat);

}  // namespace cellfly::core
