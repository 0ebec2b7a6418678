#include "cellfly/core/geodetic/geodesic.hpp"

#include <geodesic.h>

namespace cellfly::core {

namespace {

const geod_geodesic& wgs84() {
  static const geod_geodesic g = [] {
    geod_geodesic e{};
    geod_init(&e, 6378137.0, 1.0 / 298.257223563);
    return e;
  }();
  return g;
}

}  // namespace

double geodesic_distance(Vec2 a, Vec2 b) {
  double s12 = 0.0;
  geod_inverse(&wgs84(), a.y(), a.x(), b.y(), b.x(), &s12, nullptr, nullptr);
  return s12;
}

Vec2 geodesic_destination(Vec2 from, double azimuth_deg, double metres) {
  double lat = 0.0;
  double lon = 0.0;
  geod_direct(&wgs84(), from.y(), from.x(), azimuth_deg, metres, &lat, &lon, nullptr);
  return {lon, lat};
}

double geodesic_length(const std::vector<Vec2>& lonlat) {
  double sum = 0.0;
  for (std::size_t i = 1; i < lonlat.size(); ++i) sum += geodesic_distance(lonlat[i - 1], lonlat[i]);
  return sum;
}

}  // namespace cellfly::core
