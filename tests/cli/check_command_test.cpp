// `cellfly check SCENARIO TRAJECTORY`: answers on hand-worked paths, and every malformed file
// giving exit 2 with one line naming it.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"
#include "support/xml_check.hpp"

namespace cellfly::test {
namespace {

using nlohmann::json;

// A (0, 0), C (700, 700), B (1400, 0), radius 500: the straight line y = 0 is uncovered for
// 500 < x < 900 (400 m), at most 200 m from the coverage (at x = 700).
const char* kDetour =
    R"({"name": "detour", "stations": [{"id": "A", "x": 0, "y": 0}, {"id": "C", "x": 700, "y": 700},
        {"id": "B", "x": 1400, "y": 0}], "radius": 500, "start": [0, 0], "goal": [1400, 0]})";

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

TEST(CheckCommand, StraightLineLeavesTheCoverage) {
  TempDir dir;
  const auto sc = dir.write("detour.json", kDetour);
  const auto tr = dir.write("straight.csv", "x,y\n0,0\n1400,0\n");
  const CommandResult r = run_cellfly("check '" + sc.string() + "' '" + tr.string() + "' --json - --svg '" +
                                      (dir.path() / "c.svg").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_FALSE(doc["feasible"].get<bool>());
  ASSERT_EQ(doc["uncovered"].size(), 1u);
  EXPECT_NEAR(doc["uncovered"][0]["length"].get<double>(), 400.0, 1e-9);
  EXPECT_NEAR(doc["first_uncovered"][0].get<double>(), 500.0, 1e-9);
  EXPECT_GE(doc["max_violation_m"].get<double>(), 200.0);
  EXPECT_EQ(doc["legs"][0]["station"], "A");
  EXPECT_TRUE(doc["legs"][1]["station"].is_null());
  EXPECT_EQ(doc["legs"][2]["station"], "B");
  // Round through C by the lens corners (400, 300) and (1000, 300): 500 + 600 + 500 m, proved.
  EXPECT_NEAR(doc["optimum"]["length"].get<double>(), 1600.0, 1e-9);
  EXPECT_LE(doc["optimum"]["lower_bound"].get<double>(), 1600.0);
  EXPECT_GE(doc["optimum"]["upper_bound"].get<double>(), 1600.0);
  EXPECT_TRUE(doc["optimum"]["proved"].get<bool>());
  EXPECT_NE(r.err.find("optimum proved"), std::string::npos) << r.err;
  EXPECT_TRUE(doc["sequence_optimum"].is_null());
  const std::string svg = read_file(dir.path() / "c.svg");
  EXPECT_NE(svg.find("#ff00ff"), std::string::npos);  // the uncovered stretch is highlighted
  const auto xml = cellfly::testing::check_xml(svg);
  EXPECT_TRUE(xml.problem.empty()) << xml.problem;
  EXPECT_GE(xml.count.at("circle"), 3);    // the three disks (and station dots)
  EXPECT_GE(xml.count.at("polyline"), 3);  // the path, its uncovered stretch, the optimum
  EXPECT_NE(r.err.find("feasible (exact): no"), std::string::npos);
}

// Stations 800 m apart on a line: the path through the centres, given with its sequence and
// times as JSON, is feasible and optimal; the human summary goes to stdout.
// 100 stations of radius 500 every 400 m on the x axis: over the 32 stations the search over
// sequences takes, but a path as short as the 2000 m optimum reaches only the 7 with centres
// up to x = 2500, so the optimum is proved on those.
TEST(CheckCommand, OptimumIsProvedOnALargeNetworkThroughTheStationsWithinReach) {
  TempDir dir;
  std::string stations;
  for (int i = 0; i < 100; ++i) stations += (i ? ", [" : "[") + std::to_string(400 * i) + ", 0]";
  const auto sc = dir.write(
      "line.json", "{\"stations\": [" + stations + "], \"radius\": 500, \"start\": [0, 0], \"goal\": [2000, 0]}");
  const auto tr = dir.write("straight.csv", "x,y\n0,0\n2000,0\n");
  const CommandResult r = run_cellfly("check '" + sc.string() + "' '" + tr.string() + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  ASSERT_TRUE(doc.contains("optimum")) << doc.dump(2);
  const json& opt = doc["optimum"];
  EXPECT_TRUE(opt["proved"].get<bool>()) << opt.dump(2);
  EXPECT_LE(opt["lower_bound"].get<double>(), 2000.0);
  EXPECT_GE(opt["lower_bound"].get<double>(), 2000.0 * (1.0 - 1e-12));
  EXPECT_GE(opt["upper_bound"].get<double>(), 2000.0);
}

TEST(CheckCommand, ChainThroughTheCentresWithSequenceAndTimes) {
  TempDir dir;
  const auto sc = dir.write("chain.json", R"({"stations": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 800, "y": 0},
      {"id": "c", "x": 1600, "y": 0}], "radius": 500, "start": [0, 0], "goal": [1600, 0]})");
  const auto tr = dir.write("path.json", R"({"waypoints": [[0, 0], [800, 0], [1600, 0]], "sequence": ["a", "b", "c"],
      "times": [0, 40, 80]})");
  const CommandResult human = run_cellfly("check '" + sc.string() + "' '" + tr.string() + "'");
  ASSERT_EQ(human.exit_code, 0) << human.err;
  EXPECT_NE(human.out.find("feasible (exact): yes"), std::string::npos);
  EXPECT_TRUE(human.err.empty()) << human.err;
  const CommandResult r = run_cellfly("check '" + sc.string() + "' '" + tr.string() + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_TRUE(doc["feasible"].get<bool>());
  EXPECT_NEAR(doc["gap"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(doc["sequence_optimum"]["length"].get<double>(), 1600.0, 1e-6);
  EXPECT_NEAR(doc["max_speed"].get<double>(), 20.0, 1e-12);  // 800 m in 40 s
  EXPECT_EQ(doc["handovers"].size(), 2u);
  EXPECT_TRUE(doc["warnings"].empty());
}

TEST(CheckCommand, UnknownKeysAndOtherEndPointsWarn) {
  TempDir dir;
  const auto sc = dir.write("detour.json", kDetour);
  const auto tr = dir.write("t.json", R"({"waypoints": [[0, 0], [400, 0]], "colour": "red"})");
  const CommandResult r = run_cellfly("check '" + sc.string() + "' '" + tr.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("unknown key \"colour\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is not the scenario's goal"), std::string::npos) << r.err;
}

TEST(CheckCommand, MalformedFilesExitTwoWithOneLine) {
  TempDir dir;
  const auto sc = dir.write("detour.json", kDetour);
  const std::vector<std::pair<std::string, std::string>> cases{
      {"one.csv", "x,y\n0,0\n"},
      {"nan.csv", "x,y\n0,0\nnan,0\n"},
      {"word.csv", "x,y\n0,0\n1,abc\n"},
      {"short.csv", "x,y\n0,0\n1\n"},
      {"header.csv", "a,b\n0,0\n1,1\n"},
      {"empty.csv", ""},
      {"bad.json", "{\"waypoints\": [[0, 0], [1, 0]"},
      {"nullpoint.json", "{\"waypoints\": [[0, 0], [null, 0]]}"},
      {"triple.json", "{\"waypoints\": [[0, 0], [1, 0, 2]]}"},
      {"nowaypoints.json", "{\"sequence\": [\"A\"]}"},
      {"station.json", "{\"waypoints\": [[0, 0], [1, 0]], \"sequence\": [\"Z\"]}"},
      {"times.json", "{\"waypoints\": [[0, 0], [1, 0]], \"times\": [0]}"},
      {"backwards.json", "{\"waypoints\": [[0, 0], [1, 0]], \"times\": [1, 0]}"},
      {"array.json", "[[0, 0], [1, 0]]"},
  };
  for (const auto& [name, text] : cases) {
    const auto tr = dir.write(name, text);
    const CommandResult r = run_cellfly("check '" + sc.string() + "' '" + tr.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << name;
  }
  const CommandResult missing = run_cellfly("check '" + sc.string() + "' '" + (dir.path() / "none.csv").string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.csv: no such file"), std::string::npos) << missing.err;
}

// The hand-drawn example of docs/verification.md.
TEST(CheckCommand, ShippedExampleTrajectory) {
  const CommandResult r = run_cellfly("check '" + source_path("examples/scenarios/hole.json") + "' '" +
                                      source_path("examples/trajectories/hole_hand_drawn.csv") + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_TRUE(doc["feasible"].get<bool>());
  EXPECT_GT(doc["gap"].get<double>(), 0.0);
}

}  // namespace
}  // namespace cellfly::test
