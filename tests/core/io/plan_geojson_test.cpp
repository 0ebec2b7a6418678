#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cellfly/core/io/plan_geojson.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/core/scenario_json.hpp"

namespace cellfly::core {
namespace {

using nlohmann::json;

// Three unit disks on a bend: the optimum from (0, 0) to (4, 2) hands over twice.
Scenario bend() {
  Scenario sc = make_scenario({{0.0, 0.0}, {1.8, 0.0}, {3.0, 1.4}}, 1.0, {0.0, 0.0}, {3.4, 2.0});
  sc.name = "bend";
  return sc;
}

// The document as a GeoJSON reader sees it: written as text and parsed back.
json round_trip(const json& doc) { return json::parse(doc.dump()); }

std::vector<json> features_of(const json& doc, const std::string& what) {
  std::vector<json> out;
  for (const json& f : doc["features"]) {
    if (f["properties"]["feature"] == what) out.push_back(f);
  }
  return out;
}

TEST(PlanGeoJson, PathAndHandoversAreTheWaypoints) {
  const Scenario sc = bend();
  const PlanResult r = make_planner("visibility", {})->plan(sc);
  ASSERT_TRUE(r.feasible());
  ASSERT_EQ(r.handovers.size(), 2u);
  const json doc = round_trip(plan_geojson(sc, {&r}, false));
  EXPECT_EQ(doc["type"], "FeatureCollection");
  EXPECT_EQ(doc["coordinates"], "planar");
  EXPECT_EQ(doc["units"], "m");
  const auto paths = features_of(doc, "path");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0]["type"], "Feature");
  EXPECT_EQ(paths[0]["geometry"]["type"], "LineString");
  const json& line = paths[0]["geometry"]["coordinates"];
  ASSERT_EQ(line.size(), r.waypoints.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    EXPECT_EQ(line[i][0].get<double>(), r.waypoints[i].x());
    EXPECT_EQ(line[i][1].get<double>(), r.waypoints[i].y());
  }
  EXPECT_EQ(paths[0]["properties"]["method"], "visibility");
  EXPECT_EQ(paths[0]["properties"]["length"].get<double>(), r.length);
  EXPECT_EQ(paths[0]["properties"]["time"].get<double>(), r.time);
  const auto handovers = features_of(doc, "handover");
  ASSERT_EQ(handovers.size(), 2u);
  EXPECT_EQ(handovers[0]["properties"]["from"], "g0");
  EXPECT_EQ(handovers[0]["properties"]["to"], "g1");
  EXPECT_EQ(handovers[1]["properties"]["from"], "g1");
  EXPECT_EQ(handovers[1]["properties"]["to"], "g2");
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(handovers[i]["geometry"]["type"], "Point");
    EXPECT_EQ(handovers[i]["geometry"]["coordinates"][0].get<double>(), r.handovers[i].point.x());
    EXPECT_EQ(handovers[i]["geometry"]["coordinates"][1].get<double>(), r.handovers[i].point.y());
    EXPECT_EQ(handovers[i]["properties"]["kind"], std::string(to_string(r.handovers[i].kind)));
  }
  EXPECT_EQ(features_of(doc, "start")[0]["geometry"]["coordinates"], json::array({0.0, 0.0}));
  EXPECT_EQ(features_of(doc, "goal")[0]["geometry"]["coordinates"], json::array({3.4, 2.0}));
  EXPECT_TRUE(features_of(doc, "coverage").empty());
}

TEST(PlanGeoJson, DisksAreClosedCounterClockwise64Gons) {
  const Scenario sc = bend();
  const json doc = round_trip(plan_geojson(sc, {}, true));
  const auto disks = features_of(doc, "coverage");
  ASSERT_EQ(disks.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(disks[k]["geometry"]["type"], "Polygon");
    EXPECT_EQ(disks[k]["properties"]["station"], sc.stations[k].id);
    EXPECT_EQ(disks[k]["properties"]["radius"].get<double>(), 1.0);
    const json& ring = disks[k]["geometry"]["coordinates"][0];
    ASSERT_EQ(ring.size(), 65u);
    EXPECT_EQ(ring.front(), ring.back());
    double twice_area = 0.0;
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      const Vec2 a(ring[i][0].get<double>(), ring[i][1].get<double>());
      const Vec2 b(ring[i + 1][0].get<double>(), ring[i + 1][1].get<double>());
      EXPECT_NEAR((a - sc.stations[k].position).norm(), 1.0, 1e-12);
      twice_area += a.x() * b.y() - a.y() * b.x();
    }
    // A regular 64-gon inscribed in the unit circle: 32 sin(2 pi / 64), positive when
    // counter-clockwise (RFC 7946's right-hand rule).
    EXPECT_NEAR(twice_area / 2.0, 32.0 * std::sin(2.0 * M_PI / 64.0), 1e-12);
  }
  EXPECT_TRUE(features_of(doc, "path").empty());  // no plan given
}

TEST(PlanGeoJson, LonLatScenarioGivesLonLatPositions) {
  const Scenario sc =
      parse_scenario(R"({"coordinates": "lonlat", "radius": 700, "stations": [[8.5, 47.3], [8.51, 47.3]],
                                         "start": [8.5, 47.3], "goal": [8.51, 47.3], "name": "zurich"})");
  const PlanResult r = make_planner("visibility", {})->plan(sc);
  ASSERT_TRUE(r.feasible());
  const json doc = round_trip(plan_geojson(sc, {&r}, true));
  EXPECT_EQ(doc["coordinates"], "lonlat");
  EXPECT_FALSE(doc.contains("units"));
  const json line = features_of(doc, "path")[0]["geometry"]["coordinates"];
  EXPECT_NEAR(line.front()[0].get<double>(), 8.5, 1e-12);
  EXPECT_NEAR(line.front()[1].get<double>(), 47.3, 1e-12);
  EXPECT_NEAR(line.back()[0].get<double>(), 8.51, 1e-12);
  // 0.01 degrees of the parallel at 47.3 N: N cos(phi) pi / 18000 with N = a / sqrt(1 - e^2
  // sin^2(phi)) = 6389702 m, 756.29 m (the geodesic is shorter by far less than a millimetre).
  EXPECT_NEAR(features_of(doc, "path")[0]["properties"]["geodesic_length"].get<double>(), 756.29, 0.01);
  const json h = features_of(doc, "handover")[0]["geometry"]["coordinates"];
  const Vec2 expected = sc.projection->to_lonlat(r.handovers[0].point);
  EXPECT_EQ(h[0].get<double>(), expected.x());
  EXPECT_EQ(h[1].get<double>(), expected.y());
  // Mapped back to the plane, the disk's vertices are 700 m from the station.
  const json ring = features_of(doc, "coverage")[0]["geometry"]["coordinates"][0];
  for (const json& p : ring) {
    const Vec2 xy = sc.projection->to_metres({p[0].get<double>(), p[1].get<double>()});
    EXPECT_NEAR((xy - sc.stations[0].position).norm(), 700.0, 1e-6);
  }
}

TEST(PlanSvg, LabelsHandoversWithTheirStations) {
  const Scenario sc = bend();
  const PlanResult r = make_planner("visibility", {})->plan(sc);
  const std::string svg = plan_svg(sc, {{&r, "", ""}});
  EXPECT_NE(svg.find(">g0\u2192g1</text>"), std::string::npos);
  EXPECT_NE(svg.find(">g1\u2192g2</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">g0\u2192g2</text>"), std::string::npos);
}

}  // namespace
}  // namespace cellfly::core
