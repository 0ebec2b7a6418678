// --start/--goal, --geojson, lon/lat scenarios and the diagnosis of infeasible scenarios on
// plan, verify and check.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

using nlohmann::json;

const char* kPair = R"({"stations": [{"id": "A", "x": 0, "y": 0}, {"id": "B", "x": 1.5, "y": 0}], "radius": 1,
                        "start": [-0.5, 0], "goal": [2, 0]})";
// Two stations 0.01 degrees of longitude (756.3 m) apart at 47.3 N with 500 m disks.
const char* kZurich = R"({"coordinates": "lonlat", "radius": 500, "stations": [{"id": "west", "x": 8.5, "y": 47.3},
                          {"id": "east", "x": 8.51, "y": 47.3}], "start": [8.499, 47.3], "goal": [8.511, 47.3]})";
// Components {A} and {B, C} 3 m apart; via D (2.5, 3) each hop is sqrt(15.25) - 2 = 1.905 m.
const char* kGaps =
    R"({"stations": [{"id": "A", "x": 0, "y": 0}, {"id": "B", "x": 5, "y": 0}, {"id": "C", "x": 6, "y": 0},
                        {"id": "D", "x": 2.5, "y": 3}], "radius": 1, "start": [0, 0], "goal": [6, 0]})";

std::vector<json> features_of(const json& doc, const std::string& what) {
  std::vector<json> out;
  for (const json& f : doc["features"]) {
    if (f["properties"]["feature"] == what) out.push_back(f);
  }
  return out;
}

TEST(MapOutputs, PlanGeoJsonHoldsTheJsonWaypoints) {
  TempDir dir;
  const auto scenario = dir.write("pair.json", kPair);
  const auto geo = dir.path() / "plan.geojson";
  const CommandResult r =
      run_cellfly("plan '" + scenario.string() + "' --json - --geojson '" + geo.string() + "' --geojson-disks");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json plan = json::parse(r.out);
  const json doc = json::parse(read_file(geo));
  EXPECT_EQ(doc["type"], "FeatureCollection");
  EXPECT_EQ(doc["coordinates"], "planar");
  const auto paths = features_of(doc, "path");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0]["geometry"]["coordinates"], plan["waypoints"]);
  EXPECT_EQ(paths[0]["properties"]["length"], plan["length"]);
  EXPECT_EQ(paths[0]["properties"]["method"], "paper");
  const auto handovers = features_of(doc, "handover");
  ASSERT_EQ(handovers.size(), 1u);
  EXPECT_EQ(handovers[0]["properties"]["from"], "A");
  EXPECT_EQ(handovers[0]["properties"]["to"], "B");
  EXPECT_EQ(handovers[0]["geometry"]["coordinates"],
            json::array({plan["handovers"][0]["x"], plan["handovers"][0]["y"]}));
  EXPECT_EQ(features_of(doc, "coverage").size(), 2u);
}

TEST(MapOutputs, StartAndGoalOnTheCommandLine) {
  TempDir dir;
  const auto scenario = dir.write("pair.json", kPair);
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --start 0,0 --goal 1.5,0.5 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["waypoints"].front(), json::array({0.0, 0.0}));
  EXPECT_EQ(doc["waypoints"].back(), json::array({1.5, 0.5}));
  EXPECT_NEAR(doc["length"].get<double>(), std::hypot(1.5, 0.5), 1e-12);  // the straight line is covered
  const CommandResult v = run_cellfly("verify '" + scenario.string() + "' --goal=-0.2,0.1 --json -");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NEAR(json::parse(v.out)["planner_length"].get<double>(), std::hypot(0.3, 0.1), 1e-9);
}

TEST(MapOutputs, BadStartOrGoalExitsTwoWithOneLine) {
  TempDir dir;
  const auto pair = dir.write("pair.json", kPair);
  const auto zurich = dir.write("zurich.json", kZurich);
  auto error_of = [](const std::string& args) {
    const CommandResult r = run_cellfly(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    return r.err;
  };
  const std::string p = "plan '" + pair.string() + "' ";
  EXPECT_EQ(error_of(p + "--start 1"), "cellfly: error: --start 1: expected two numbers X,Y\n");
  EXPECT_EQ(error_of(p + "--start 1,2,3"), "cellfly: error: --start 1,2,3: expected two numbers X,Y\n");
  EXPECT_EQ(error_of(p + "--goal a,2"), "cellfly: error: --goal a,2: expected two numbers X,Y\n");
  EXPECT_EQ(error_of(p + "--goal '1, 2'"), "cellfly: error: --goal 1, 2: expected two numbers X,Y\n");
  EXPECT_EQ(error_of(p + "--start nan,0"), "cellfly: error: --start nan,0: the numbers must be finite\n");
  EXPECT_EQ(error_of(p + "--start 2e9,0"), "cellfly: error: --start 2e9,0: out of range (|x|, |y| <= 1e9 m)\n");
  EXPECT_EQ(error_of(p + "--start 0,0 --queries q.json"),
            "cellfly: error: --start/--goal and --queries exclude each other\n");
  const std::string z = "plan '" + zurich.string() + "' ";
  EXPECT_EQ(error_of(z + "--goal 8.5,95"), "cellfly: error: --goal: latitude 95 is out of range (-90, 90)\n");
  EXPECT_EQ(error_of(z + "--goal 181,47"), "cellfly: error: --goal: longitude 181 is out of range [-180, 180]\n");
  EXPECT_EQ(error_of(z + "--start 8.5").substr(0, 63),
            "cellfly: error: --start 8.5: expected two numbers X,Y (lon,lat)");
  EXPECT_NE(error_of(z + "--start 30,47.3").find("one projection reaches 1000 km"), std::string::npos);
  EXPECT_EQ(error_of("check '" + pair.string() + "' t.json --start x"),
            "cellfly: error: --start x: expected two numbers X,Y\n");
  EXPECT_NE(error_of(p + "--geojson-disks").find("--geojson-disks requires --geojson"), std::string::npos);
  EXPECT_EQ(error_of(p + "--json - --geojson -"),
            "cellfly: error: --json - and --geojson - cannot both write to stdout\n");
}

TEST(MapOutputs, LonLatScenarioPlansInMetresAndAnswersInLonLat) {
  TempDir dir;
  const auto scenario = dir.write("zurich.json", kZurich);
  const auto geo = dir.path() / "z.geojson";
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --json - --geojson '" + geo.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json plan = json::parse(r.out);
  ASSERT_TRUE(plan["feasible"].get<bool>());
  EXPECT_EQ(plan["coordinates"], "lonlat");
  // 0.012 degrees of the parallel at 47.3 N: N cos(phi) pi / 15000 = 907.5508397 m with
  // N = a / sqrt(1 - e^2 sin^2(phi)) = 6389698.857 m; the geodesic is shorter by about 1 um.
  EXPECT_NEAR(plan["geodesic_length"].get<double>(), 907.55084, 1e-5);
  EXPECT_NEAR(plan["length"].get<double>() / plan["geodesic_length"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(plan["waypoints_lonlat"][0][0].get<double>(), 8.499, 1e-12);
  EXPECT_NEAR(plan["waypoints_lonlat"][0][1].get<double>(), 47.3, 1e-12);
  ASSERT_EQ(plan["handovers"].size(), 1u);
  // The handover is in the lens of the two disks, on the straight path, which like the
  // geodesic bulges north of the parallel: by at most L^2 tan(phi) / 8N = 1.75 cm, 1.6e-7
  // degrees of latitude, in the middle.
  EXPECT_GT(plan["handovers"][0]["lonlat"][0].get<double>(), 8.5);
  EXPECT_LT(plan["handovers"][0]["lonlat"][0].get<double>(), 8.51);
  EXPECT_GT(plan["handovers"][0]["lonlat"][1].get<double>(), 47.3);
  EXPECT_LT(plan["handovers"][0]["lonlat"][1].get<double>(), 47.3 + 1.6e-7);
  EXPECT_NE(r.err.find("geodesic length: 907.6 m on the WGS84 ellipsoid   planned in: +proj=sterea"), std::string::npos)
      << r.err;
  const json doc = json::parse(read_file(geo));
  EXPECT_EQ(doc["coordinates"], "lonlat");
  EXPECT_EQ(features_of(doc, "path")[0]["geometry"]["coordinates"], plan["waypoints_lonlat"]);
  EXPECT_EQ(features_of(doc, "handover")[0]["geometry"]["coordinates"], plan["handovers"][0]["lonlat"]);

  // The same mission given on the command line in lon,lat.
  const CommandResult again =
      run_cellfly("plan '" + scenario.string() + "' --start 8.499,47.3 --goal 8.505,47.3 --json -");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NEAR(json::parse(again.out)["geodesic_length"].get<double>(), 0.5 * 907.55084, 1e-5);
}

// Two stations 0.01 degrees of longitude (1064.6 m) apart at 17 S on either side of the
// antimeridian (Fiji); each 600 m disk reaches over it (0.005 degrees there is 532.3 m).
const char* kFiji = R"({"coordinates": "lonlat", "radius": 600, "stations": [{"id": "west", "x": 179.995, "y": -17},
    {"id": "east", "x": -179.995, "y": -17}], "start": [179.991, -17.001], "goal": [-179.991, -16.999]})";

void expect_lonlat_in_range(const json& position) {
  EXPECT_GE(position[0].get<double>(), -180.0) << position;
  EXPECT_LE(position[0].get<double>(), 180.0) << position;
  EXPECT_GE(position[1].get<double>(), -90.0) << position;
  EXPECT_LE(position[1].get<double>(), 90.0) << position;
}

TEST(MapOutputs, GeoJsonIsCutAtTheAntimeridian) {
  TempDir dir;
  const auto scenario = dir.write("fiji.json", kFiji);
  const auto geo = dir.path() / "f.geojson";
  const CommandResult r =
      run_cellfly("plan '" + scenario.string() + "' --json - --geojson '" + geo.string() + "' --geojson-disks");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json plan = json::parse(r.out);
  ASSERT_TRUE(plan["feasible"].get<bool>());
  // The planar projection is centred on the antimeridian: the path is the short way over it,
  // 0.018 degrees of longitude (1916 m) and 0.002 of latitude (221 m), not around the Earth.
  EXPECT_LT(plan["length"].get<double>(), 2000.0);
  EXPECT_GT(plan["length"].get<double>(), 1900.0);
  EXPECT_NEAR(plan["length"].get<double>() / plan["geodesic_length"].get<double>(), 1.0, 1e-6);
  const json doc = json::parse(read_file(geo));

  // The path: a MultiLineString of the waypoints with the cut point inserted.
  const json& waypoints = plan["waypoints_lonlat"];
  std::size_t cross = 0;  // the waypoint after the step over the antimeridian
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if (waypoints[i - 1][0].get<double>() > 0.0 && waypoints[i][0].get<double>() < 0.0) cross = i;
  }
  ASSERT_GT(cross, 0u) << waypoints;
  const double lon_a = waypoints[cross - 1][0].get<double>();
  const double lat_a = waypoints[cross - 1][1].get<double>();
  const double lon_b = waypoints[cross][0].get<double>() + 360.0;
  const double lat_b = waypoints[cross][1].get<double>();
  const double lat_cut = lat_a + (180.0 - lon_a) / (lon_b - lon_a) * (lat_b - lat_a);
  const json path = features_of(doc, "path").at(0)["geometry"];
  ASSERT_EQ(path["type"], "MultiLineString");
  ASSERT_EQ(path["coordinates"].size(), 2u);
  const json& west = path["coordinates"][0];
  const json& east = path["coordinates"][1];
  ASSERT_EQ(west.size() + east.size(), waypoints.size() + 2);
  for (std::size_t i = 0; i < cross; ++i) EXPECT_EQ(west[i], waypoints[i]);
  for (std::size_t i = cross; i < waypoints.size(); ++i) EXPECT_EQ(east[i - cross + 1], waypoints[i]);
  EXPECT_EQ(west.back()[0].get<double>(), 180.0);
  EXPECT_EQ(east.front()[0].get<double>(), -180.0);
  EXPECT_NEAR(west.back()[1].get<double>(), lat_cut, 1e-12);
  EXPECT_NEAR(east.front()[1].get<double>(), lat_cut, 1e-12);

  // The disks: a MultiPolygon each, its west part within [179.98, 180], its east part within
  // [-180, -179.98] (600 m is 0.0056 degrees of longitude), both closed, meeting on the
  // antimeridian at the same two latitudes.
  const std::vector<json> disks = features_of(doc, "coverage");
  ASSERT_EQ(disks.size(), 2u);
  for (const json& disk : disks) {
    ASSERT_EQ(disk["geometry"]["type"], "MultiPolygon") << disk["properties"];
    const json& parts = disk["geometry"]["coordinates"];
    ASSERT_EQ(parts.size(), 2u);
    std::vector<std::vector<double>> cut_latitudes(2);
    for (std::size_t side = 0; side < 2; ++side) {
      ASSERT_EQ(parts[side].size(), 1u);  // one ring, no holes
      const json& ring = parts[side][0];
      ASSERT_GE(ring.size(), 4u);
      EXPECT_EQ(ring.front(), ring.back());
      for (const json& q : ring) {
        expect_lonlat_in_range(q);
        const double lon = q[0].get<double>();
        if (side == 0) {
          EXPECT_GE(lon, 179.98);
        } else {
          EXPECT_LE(lon, -179.98);
        }
        if (std::abs(lon) == 180.0 && &q != &ring.back()) cut_latitudes[side].push_back(q[1].get<double>());
      }
    }
    ASSERT_EQ(cut_latitudes[0].size(), 2u);
    std::sort(cut_latitudes[0].begin(), cut_latitudes[0].end());
    std::sort(cut_latitudes[1].begin(), cut_latitudes[1].end());
    EXPECT_EQ(cut_latitudes[0], cut_latitudes[1]);
  }
  for (const json& f : doc["features"]) {
    if (f["geometry"]["type"] == "Point") expect_lonlat_in_range(f["geometry"]["coordinates"]);
  }
}

TEST(MapOutputs, CheckTakesALonLatTrajectoryAndWritesGeoJson) {
  TempDir dir;
  const auto scenario = dir.write("zurich.json", kZurich);
  const auto trajectory = dir.write("t.json", R"({"waypoints": [[8.499, 47.3], [8.505, 47.3001], [8.511, 47.3]]})");
  const auto geo = dir.path() / "c.geojson";
  const CommandResult r = run_cellfly("check '" + scenario.string() + "' '" + trajectory.string() +
                                      "' --json - --geojson '" + geo.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json c = json::parse(r.out);
  EXPECT_TRUE(c["feasible"].get<bool>());
  EXPECT_GT(c["length"].get<double>(), 907.5);
  const json doc = json::parse(read_file(geo));
  const auto paths = features_of(doc, "path");
  ASSERT_EQ(paths.size(), 2u);  // the trajectory and the optimum
  EXPECT_EQ(paths[0]["properties"]["method"], "trajectory");
  EXPECT_NEAR(paths[0]["geometry"]["coordinates"][1][1].get<double>(), 47.3001, 1e-12);
  EXPECT_EQ(paths[1]["properties"]["method"], "global");
  const auto bad = dir.write("bad.json", R"({"waypoints": [[8.499, 47.3], [8.5, 91]]})");
  const CommandResult b = run_cellfly("check '" + scenario.string() + "' '" + bad.string() + "'");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_EQ(b.err, "cellfly: error: " + bad.string() + ": waypoints[1]: latitude 91 is out of range (-90, 90)\n");
}

TEST(MapOutputs, DisconnectedScenarioSaysWhereAndByHowMuch) {
  TempDir dir;
  const auto scenario = dir.write("gaps.json", kGaps);
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["status"], "disconnected");
  const json& b = doc["diagnosis"]["bottleneck"];
  EXPECT_NEAR(b["distance"].get<double>(), std::sqrt(15.25) - 2.0, 1e-12);
  EXPECT_EQ(doc["diagnosis"]["outages"].size(), 2u);
  EXPECT_EQ(doc["diagnosis"]["outages"][0]["from"], "A");
  EXPECT_EQ(doc["diagnosis"]["outages"][0]["to"], "D");
  EXPECT_EQ(doc["diagnosis"]["outages"][1]["from"], "D");
  EXPECT_EQ(doc["diagnosis"]["outages"][1]["to"], "B");
  EXPECT_NE(r.err.find("least outage to connect start and goal: 1.9 m, between "), std::string::npos) << r.err;
  const CommandResult v = run_cellfly("verify '" + scenario.string() + "' --json -");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NEAR(json::parse(v.out)["diagnosis"]["bottleneck"]["distance"].get<double>(), std::sqrt(15.25) - 2.0, 1e-12);
}

TEST(MapOutputs, UncoveredStartSaysTheNearestCoverage) {
  TempDir dir;
  const auto scenario = dir.write("gaps.json", kGaps);
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --start 0,-4 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["status"], "start-uncovered");
  EXPECT_EQ(doc["diagnosis"]["start"]["station"], "A");
  EXPECT_DOUBLE_EQ(doc["diagnosis"]["start"]["distance"].get<double>(), 3.0);
  EXPECT_EQ(doc["diagnosis"]["start"]["point"], json::array({0.0, -1.0}));
  EXPECT_TRUE(doc["diagnosis"]["goal"].is_null());
  EXPECT_NE(r.err.find("start uncovered: 3.0 m from the coverage of A (nearest covered point (0, -1))"),
            std::string::npos);
}

TEST(MapOutputs, QueriesGetADiagnosisEach) {
  TempDir dir;
  const auto scenario = dir.write("gaps.json", kGaps);
  const auto queries = dir.write("q.json", R"([{"start": [0, 0], "goal": [6, 0]}, {"start": [5, 0], "goal": [6, 0]},
                                               {"start": [0, 0], "goal": [9, 0]}])");
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --queries '" + queries.string() + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  ASSERT_EQ(doc["queries"].size(), 3u);
  EXPECT_NEAR(doc["queries"][0]["diagnosis"]["bottleneck"]["distance"].get<double>(), std::sqrt(15.25) - 2.0, 1e-12);
  EXPECT_FALSE(doc["queries"][1].contains("diagnosis"));
  EXPECT_DOUBLE_EQ(doc["queries"][2]["diagnosis"]["goal"]["distance"].get<double>(), 2.0);  // 9 - 6 - 1
  EXPECT_EQ(doc["queries"][2]["diagnosis"]["goal"]["station"], "C");
}

TEST(MapOutputs, BundledLonLatExamplePlans) {
  const std::string scenario = source_path("examples/scenarios/zurich_lonlat.json");
  const CommandResult r =
      run_cellfly("plan '" + scenario + "' --method global --start 8.505,47.372 --goal 8.55,47.39 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  ASSERT_TRUE(doc["feasible"].get<bool>());
  // Within 3 km of the projection's centre the scale is 1 to 1e-7.
  EXPECT_NEAR(doc["length"].get<double>() / doc["geodesic_length"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(doc["waypoints_lonlat"].back()[0].get<double>(), 8.55, 1e-12);
  EXPECT_NEAR(doc["waypoints_lonlat"].back()[1].get<double>(), 47.39, 1e-12);
}

TEST(MapOutputs, SvgLabelsTheHandovers) {
  TempDir dir;
  const auto scenario = dir.write("pair.json", kPair);
  const auto svg = dir.path() / "p.svg";
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --svg '" + svg.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_file(svg).find(">A\u2192B</text>"), std::string::npos);
}

}  // namespace
}  // namespace cellfly::test
