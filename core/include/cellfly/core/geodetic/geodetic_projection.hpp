#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cellfly/geometry/vec2.hpp"

namespace cellfly::core {

using geometry::Vec2;

/// How far from its centre a projection reaches (great-circle metres): farther points are
/// rejected. There the scale of the stereographic projection is 1.006 (docs/math.md, "Geodetic
/// coordinates"); lengths near the centre are true to 1e-4 within 127 km of it.
inline constexpr double kMaxProjectionReach = 1'000'000.0;

/// The plane a lon/lat scenario is planned in: PROJ's oblique stereographic projection of the
/// WGS84 ellipsoid (conformal) centred on the network, with scale 1 at its centre. Points are
/// [longitude, latitude] in degrees and [x, y] in metres (x east, y north). Copies share one
/// PROJ object; calls are serialised, so a projection may be used from several threads.
class GeodeticProjection {
 public:
  /// Centred at `centre` = [lon, lat] (degrees; latitude in (-90, 90)).
  explicit GeodeticProjection(Vec2 centre);

  /// Centred on the points' mean direction from the Earth's centre (works across the
  /// antimeridian). `lonlat` must be non-empty and valid (lonlat_error).
  static GeodeticProjection centred_on(const std::vector<Vec2>& lonlat);

  [[nodiscard]] Vec2 to_metres(Vec2 lonlat) const;
  [[nodiscard]] Vec2 to_lonlat(Vec2 metres) const;
  [[nodiscard]] Vec2 centre() const { return centre_; }
  /// The PROJ definition, e.g. "+proj=sterea +lat_0=... +lon_0=... +k=1 +ellps=WGS84".
  [[nodiscard]] const std::string& definition() const { return definition_; }
  /// Great-circle (geodesic) distance of a point from the centre, metres.
  [[nodiscard]] double reach(Vec2 lonlat) const;
  /// |k - 1| for the projection's point scale k at `lonlat`: the relative error of a short
  /// length measured in the plane there.
  [[nodiscard]] double scale_error(Vec2 lonlat) const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
  Vec2 centre_;
  std::string definition_;
};

/// "" for a valid [lon, lat] (finite, longitude in [-180, 180], latitude in (-90, 90)), else
/// what is wrong, e.g. "latitude 95 is out of range (-90, 90)".
std::string lonlat_error(Vec2 lonlat);

}  // namespace cellfly::core
