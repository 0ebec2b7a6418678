// `cellfly check TRAJECTORY --max-outage/--total-outage`: the pieces of a given path outside
// the coverage, against hand-computed ones, and the limits met or not.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"

namespace cellfly::test {
namespace {

// Disks of radius 100 m at x = 0, 300, 600 (gaps of 100 m), 10 m/s.
const char* const kChainScenario =
    R"({"name": "chain", "stations": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 300, "y": 0},
        {"id": "c", "x": 600, "y": 0}], "radius": 100, "start": [-50, 0], "goal": [650, 0], "uav": {"speed": 10}})";

// A detour over (0, 150), then the centre line: three pieces. The detour leaves disk a on
// (-50,0)->(0,150) at t with |(-50 + 50t, 150t)| = 100, i.e. 10t^2 - 2t - 3 = 0, and comes
// back symmetrically, so its piece is 2 (1 - t) sqrt(50^2 + 150^2) long, across the waypoint.
const char* const kDetourPath = "x,y\n-50,0\n0,150\n50,0\n650,0\n";

double detour_t() { return (2.0 + std::sqrt(4.0 + 120.0)) / 20.0; }
double detour_piece() { return 2.0 * (1.0 - detour_t()) * std::hypot(50.0, 150.0); }

TEST(CheckOutageCli, PiecesOfADetourAgainstTheMaxLimit) {
  const TempDir dir;
  const auto sc = dir.write("chain.json", kChainScenario);
  const auto path = dir.write("detour.csv", kDetourPath);
  const CommandResult r = run_cellfly("check '" + sc.string() + "' '" + path.string() + "' --max-outage 10.5 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["outages"].size(), 3u);
  const auto& first = doc["outages"][0];
  EXPECT_NEAR(first["from"][0].get<double>(), -50.0 + 50.0 * detour_t(), 1e-7);
  EXPECT_NEAR(first["from"][1].get<double>(), 150.0 * detour_t(), 1e-7);
  EXPECT_NEAR(first["to"][0].get<double>(), 50.0 - 50.0 * detour_t(), 1e-7);
  EXPECT_NEAR(first["to"][1].get<double>(), 150.0 * detour_t(), 1e-7);
  EXPECT_NEAR(first["length"].get<double>(), detour_piece(), 1e-7);
  EXPECT_NEAR(first["duration"].get<double>(), detour_piece() / 10.0, 1e-8);
  for (int i : {1, 2}) {
    EXPECT_NEAR(doc["outages"][i]["from"][0].get<double>(), 300.0 * i - 200.0, 1e-7);
    EXPECT_NEAR(doc["outages"][i]["to"][0].get<double>(), 300.0 * i - 100.0, 1e-7);
    EXPECT_NEAR(doc["outages"][i]["duration"].get<double>(), 10.0, 1e-8);
  }
  EXPECT_NEAR(doc["outage_max_duration"].get<double>(), detour_piece() / 10.0, 1e-8);
  EXPECT_NEAR(doc["outage_total_duration"].get<double>(), 20.0 + detour_piece() / 10.0, 1e-8);
  EXPECT_EQ(doc["outage_limits"]["max_duration_s"].get<double>(), 10.5);
  EXPECT_FALSE(doc["outage_limits_met"].get<bool>());
  EXPECT_EQ(doc["outage_pieces_within_max"], nlohmann::json::array({false, true, true}));
  EXPECT_NE(r.err.find("outages: 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limits NOT met"), std::string::npos) << r.err;
}

TEST(CheckOutageCli, BothLimitsOnTheDetour) {
  const TempDir dir;
  const auto sc = dir.write("chain.json", kChainScenario);
  const auto path = dir.write("detour.csv", kDetourPath);
  // 10.854 s longest and 30.854 s in all: within 11 and 31, not within a total of 30.
  const CommandResult met =
      run_cellfly("check '" + sc.string() + "' '" + path.string() + "' --max-outage 11 --total-outage 31 --json -");
  ASSERT_EQ(met.exit_code, 0) << met.err;
  const auto doc = nlohmann::json::parse(met.out);
  EXPECT_TRUE(doc["outage_limits_met"].get<bool>());
  EXPECT_EQ(doc["outage_limits"]["total_duration_s"].get<double>(), 31.0);
  EXPECT_EQ(doc["outage_pieces_within_max"], nlohmann::json::array({true, true, true}));
  const CommandResult over = run_cellfly("check '" + sc.string() + "' '" + path.string() + "' --total-outage 30");
  ASSERT_EQ(over.exit_code, 0) << over.err;
  EXPECT_NE(over.out.find("outage limits: max none, total 30 s"), std::string::npos) << over.out;
  EXPECT_NE(over.out.find("limits NOT met"), std::string::npos) << over.out;
}

TEST(CheckOutageCli, BadDurationsExitTwoWithOneLine) {
  const TempDir dir;
  const auto sc = dir.write("chain.json", kChainScenario);
  const auto path = dir.write("detour.csv", kDetourPath);
  for (const std::string& flag : {"--max-outage -1", "--max-outage nan", "--total-outage -2", "--total-outage x"}) {
    const CommandResult r = run_cellfly("check '" + sc.string() + "' '" + path.string() + "' " + flag);
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << flag << ": " << r.err;
    EXPECT_NE(r.err.find("must be a number of seconds >= 0"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace cellfly::test
