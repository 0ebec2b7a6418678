#include "cellfly/core/io/plan_geojson.hpp"

#include <cmath>
#include <numbers>

#include "antimeridian_split.hpp"
#include "cellfly/core/geodetic/geodesic.hpp"

namespace cellfly::core {

namespace {

using nlohmann::json;

class Positions {
 public:
  explicit Positions(const Scenario& sc) : sc_(sc) {}
  [[nodiscard]] Vec2 given(const Vec2& p) const { return sc_.projection ? sc_.projection->to_lonlat(p) : p; }
  [[nodiscard]] bool lonlat() const { return sc_.projection.has_value(); }
  [[nodiscard]] json position(const Vec2& p) const {
    const Vec2 q = given(p);
    return json::array({q.x(), q.y()});
  }

 private:
  const Scenario& sc_;
};

json feature(json geometry, json properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

json point(const Positions& at, const Vec2& p) { return {{"type", "Point"}, {"coordinates", at.position(p)}}; }

json station_id(const Scenario& sc, int k) {
  return k < 0 ? json(nullptr) : json(sc.stations[static_cast<std::size_t>(k)].id);
}

json positions(const std::vector<Vec2>& points) {
  json out = json::array();
  for (const Vec2& p : points) out.push_back(json::array({p.x(), p.y()}));
  return out;
}

// A Polygon, or for a lon/lat disk across the antimeridian the MultiPolygon of its two sides.
json disk_polygon(const Positions& at, const Station& s) {
  std::vector<Vec2> ring;
  for (int k = 0; k < kGeoJsonDiskVertices; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / kGeoJsonDiskVertices;
    ring.push_back(at.given(s.position + s.radius * Vec2(std::cos(angle), std::sin(angle))));
  }
  ring.push_back(ring.front());  // a closed ring: the first position again
  const std::vector<std::vector<Vec2>> parts =
      at.lonlat() ? split_ring_at_antimeridian(ring) : std::vector<std::vector<Vec2>>{ring};
  if (parts.size() == 1) return {{"type", "Polygon"}, {"coordinates", json::array({positions(parts[0])})}};
  json polygons = json::array();
  for (const std::vector<Vec2>& part : parts) polygons.push_back(json::array({positions(part)}));
  return {{"type", "MultiPolygon"}, {"coordinates", polygons}};
}

// A LineString, or for a lon/lat path across the antimeridian the MultiLineString of its pieces.
json path_line(const Positions& at, const std::vector<Vec2>& lonlat) {
  const std::vector<std::vector<Vec2>> pieces =
      at.lonlat() ? split_line_at_antimeridian(lonlat) : std::vector<std::vector<Vec2>>{lonlat};
  if (pieces.size() == 1) return {{"type", "LineString"}, {"coordinates", positions(pieces[0])}};
  json lines = json::array();
  for (const std::vector<Vec2>& piece : pieces) lines.push_back(positions(piece));
  return {{"type", "MultiLineString"}, {"coordinates", lines}};
}

}  // namespace

nlohmann::json plan_geojson(const Scenario& sc, const std::vector<const PlanResult*>& plans, bool disks) {
  const Positions at(sc);
  json features = json::array();
  if (disks) {
    for (const Station& s : sc.stations) {
      features.push_back(
          feature(disk_polygon(at, s), {{"feature", "coverage"}, {"station", s.id}, {"radius", s.radius}}));
    }
  }
  for (const PlanResult* r : plans) {
    if (!r->feasible() || r->waypoints.size() < 2) continue;
    std::vector<Vec2> lonlat;
    for (const Vec2& p : r->waypoints) lonlat.push_back(at.given(p));
    json properties = {{"feature", "path"}, {"method", r->method}, {"length", r->length}, {"time", r->time}};
    if (sc.projection) properties["geodesic_length"] = geodesic_length(lonlat);
    features.push_back(feature(path_line(at, lonlat), properties));
    for (const Handover& h : r->handovers) {
      features.push_back(feature(point(at, h.point), {{"feature", "handover"},
                                                      {"method", r->method},
                                                      {"from", station_id(sc, h.from)},
                                                      {"to", station_id(sc, h.to)},
                                                      {"kind", std::string(to_string(h.kind))}}));
    }
  }
  features.push_back(feature(point(at, sc.start), {{"feature", "start"}}));
  features.push_back(feature(point(at, sc.goal), {{"feature", "goal"}}));
  json doc = {{"type", "FeatureCollection"}, {"coordinates", sc.projection ? "lonlat" : "planar"}};
  if (!sc.projection) doc["units"] = "m";
  if (!sc.name.empty()) doc["name"] = sc.name;
  doc["features"] = features;
  return doc;
}

}  // namespace cellfly::core
