#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "cellfly/core/geodetic/geodesic.hpp"
#include "cellfly/core/geodetic/lonlat_scenario.hpp"
#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/core/scenario_json.hpp"

namespace cellfly::core {
namespace {

Vec2 destination(Vec2 from, double azimuth_deg, double metres) {
  return geodesic_destination(from, azimuth_deg, metres);
}

std::string lonlat_text(Vec2 p) {
  std::ostringstream os;
  os << std::setprecision(17) << "[" << p.x() << ", " << p.y() << "]";
  return os.str();
}

// A chain of 500 m disks every 800 m along the geodesic from `start` (azimuth, length).
std::string corridor(Vec2 start, double azimuth, double length, Vec2* goal) {
  std::ostringstream os;
  os << R"({"coordinates": "lonlat", "radius": 500, "stations": [)";
  const int n = static_cast<int>(std::ceil(length / 800.0));
  for (int i = 0; i <= n; ++i) os << (i ? ", " : "") << lonlat_text(destination(start, azimuth, length * i / n));
  *goal = destination(start, azimuth, length);
  os << "], \"start\": " << lonlat_text(start) << ", \"goal\": " << lonlat_text(*goal) << "}";
  return os.str();
}

std::string message_of(const std::string& text) {
  try {
    (void)parse_scenario(text, "t.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

struct Mission {
  Vec2 start;
  double azimuth;
};

TEST(LonLatScenario, TwoHundredKilometreMissionsHaveTheGeodesicLength) {
  // Straight corridors: the optimum follows the geodesic from start to goal, so its length
  // (planar metres in the projection) must be the geodesic distance to 1e-4.
  const std::vector<Mission> missions{{{-1.0, 0.0}, 90.0},   {{5.0, 44.0}, 30.0},    {{-60.0, -45.0}, 0.0},
                                      {{20.0, 69.0}, 120.0}, {{179.0, -17.0}, 80.0}, {{-150.0, 61.0}, 200.0}};
  for (const Mission& m : missions) {
    Vec2 goal;
    const Scenario sc = parse_scenario(corridor(m.start, m.azimuth, 2e5, &goal), "t.json");
    ASSERT_TRUE(sc.projection.has_value());
    const PlanResult r = make_planner("global", {})->plan(sc);
    ASSERT_TRUE(r.feasible()) << m.start.transpose();
    const double truth = geodesic_distance(m.start, goal);
    EXPECT_NEAR(truth, 2e5, 1e-3);
    EXPECT_NEAR(r.length / truth, 1.0, 1e-4) << m.start.transpose() << " azimuth " << m.azimuth;
    const nlohmann::json doc = plan_to_json(r, sc);
    EXPECT_EQ(doc["coordinates"], "lonlat");
    EXPECT_NEAR(doc["geodesic_length"].get<double>() / truth, 1.0, 1e-6);
    ASSERT_EQ(doc["waypoints_lonlat"].size(), r.waypoints.size());
    EXPECT_NEAR(doc["waypoints_lonlat"][0][0].get<double>(), m.start.x(), 1e-9);
    EXPECT_NEAR(doc["waypoints_lonlat"][0][1].get<double>(), m.start.y(), 1e-9);
    const auto& last = doc["waypoints_lonlat"].back();
    EXPECT_NEAR(std::remainder(last[0].get<double>() - goal.x(), 360.0), 0.0, 1e-9);
    EXPECT_NEAR(last[1].get<double>(), goal.y(), 1e-9);
    for (std::size_t i = 0; i < r.handovers.size(); ++i) {
      const Vec2 h = sc.projection->to_lonlat(r.handovers[i].point);
      EXPECT_EQ(doc["handovers"][i]["lonlat"][0].get<double>(), h.x());
      EXPECT_EQ(doc["handovers"][i]["lonlat"][1].get<double>(), h.y());
    }
  }
}

TEST(LonLatScenario, KeepsRadiiInMetres) {
  // Two stations 1.2 km apart on the equator with 500 m disks do not touch; with 700 m they do.
  const Vec2 b = destination({0.0, 0.0}, 90.0, 1200.0);
  const std::string base = R"({"coordinates": "lonlat", "stations": [[0, 0], )" + lonlat_text(b) +
                           R"(], "start": [0, 0], "goal": )" + lonlat_text(b) + ", \"radius\": ";
  EXPECT_FALSE(make_planner("visibility", {})->plan(parse_scenario(base + "500}")).feasible());
  const PlanResult r = make_planner("visibility", {})->plan(parse_scenario(base + "700}"));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 1200.0, 1e-3);
}

TEST(LonLatScenario, WritesItselfBackInLonLat) {
  const Scenario sc = parse_scenario(
      R"({"coordinates": "lonlat", "radius": 900, "stations": [[8.5, 47.3], [8.51, 47.3]], "start": [8.5, 47.3],
          "goal": [8.51, 47.3], "queries": [{"start": [8.501, 47.3], "goal": [8.509, 47.3]}]})");
  const Scenario again = parse_scenario(scenario_to_json(sc));
  ASSERT_TRUE(again.projection.has_value());
  EXPECT_LT((again.projection->to_lonlat(again.stations[1].position) - Vec2(8.51, 47.3)).norm(), 1e-12);
  EXPECT_LT((again.projection->to_lonlat(again.queries[0].goal) - Vec2(8.509, 47.3)).norm(), 1e-12);
  EXPECT_LT((again.goal - sc.goal).norm(), 1e-6);
}

TEST(LonLatScenario, PlanarIsTheDefault) {
  const Scenario sc = parse_scenario(R"({"radius": 1, "stations": [[0, 0]], "start": [0, 0], "goal": [0.5, 0]})");
  EXPECT_FALSE(sc.projection.has_value());
  EXPECT_EQ(sc.goal, Vec2(0.5, 0.0));
  const Scenario planar = parse_scenario(
      R"({"coordinates": "planar", "radius": 1, "stations": [[0, 0]], "start": [0, 0], "goal": [0.5, 0]})");
  EXPECT_FALSE(planar.projection.has_value());
}

TEST(LonLatScenario, BadCoordinatesGiveOneLine) {
  const std::string tail = R"(, "radius": 500, "start": [0, 0], "goal": [0, 0.001]})";
  EXPECT_EQ(message_of(R"({"coordinates": "utm", "stations": [[0, 0]])" + tail),
            "t.json: coordinates must be \"planar\" or \"lonlat\", got \"utm\"");
  EXPECT_EQ(message_of(R"({"coordinates": 1, "stations": [[0, 0]])" + tail),
            "t.json: coordinates must be \"planar\" or \"lonlat\", got number");
  EXPECT_EQ(message_of(R"({"coordinates": "lonlat", "stations": [[0, 0], [181, 0]])" + tail),
            "t.json: stations[1]: longitude 181 is out of range [-180, 180]");
  EXPECT_EQ(message_of(R"({"coordinates": "lonlat", "stations": [[0, 90]])" + tail),
            "t.json: stations[0]: latitude 90 is out of range (-90, 90)");
  EXPECT_EQ(message_of(
                R"({"coordinates": "lonlat", "stations": [[0, 0]], "radius": 500, "start": [0, -91], "goal": [0, 0]})"),
            "t.json: start: latitude -91 is out of range (-90, 90)");
  EXPECT_EQ(
      message_of(R"({"coordinates": "lonlat", "stations": [[0, 0]], "radius": 500, "start": [0, 0], "goal": [0, 0],
                          "queries": [{"start": [0, 0], "goal": [-180.01, 0]}]})"),
      "t.json: queries[0].goal: longitude -180.01 is out of range [-180, 180]");
  // 20 degrees of longitude apart on the equator: about 1113 km from the centre each way.
  const std::string wide = message_of(R"({"coordinates": "lonlat", "stations": [[-10, 0], [10, 0]])" + tail);
  EXPECT_EQ(wide.substr(0, 40), "t.json: stations[0] = [-10, 0] is 1113.1");
  EXPECT_NE(wide.find("one projection reaches 1000 km (split the network into regions)"), std::string::npos) << wide;
}

TEST(LonLatScenario, ChecksMorePointsAsTheScenarios) {
  const Scenario sc = parse_scenario(R"({"coordinates": "lonlat", "stations": [[0, 0]], "radius": 500, "start": [0, 0],
                                         "goal": [0, 0.001]})");
  const Vec2 p = checked_to_metres(*sc.projection, {0.001, 0.0}, "--start");
  EXPECT_NEAR(p.x(), 111.32, 0.01);  // a thousandth of a degree of the equator, a * pi / 180000
  // The centre is a third of the way to the goal (two of the three points are at [0, 0]):
  // 0.001 / 3 degrees of the meridian, 110574.3 m a degree at the equator, a (1 - e^2) pi / 180.
  EXPECT_NEAR(p.y(), -36.86, 0.05);
  auto message = [&](Vec2 q) {
    try {
      (void)checked_to_metres(*sc.projection, q, "--start");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message({0.0, std::nan("")}), "--start: latitude nan is not finite");
  // The meridian arc from the equator to 30 degrees is 3320.11 km.
  EXPECT_EQ(message({0.0, 30.0}).substr(0, 27), "--start = [0, 30] is 3320.0");
}

}  // namespace
}  // namespace cellfly::core
