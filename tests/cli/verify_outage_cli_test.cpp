// `cellfly verify` of outage plans: the JSON against hand-computed pieces and lengths.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"

namespace cellfly::test {
namespace {

// Disks of radius 100 m centred every 300 m on the x axis (gaps of 100 m, 10 s at 10 m/s),
// start 50 m left of the first centre, goal 50 m right of the last.
std::string chain_scenario(int disks, const std::string& outage = "") {
  std::string stations;
  for (int i = 0; i < disks; ++i) {
    stations += (i ? ", " : "") + std::string(R"({"id": "s)") + std::to_string(i) + R"(", "x": )" +
                std::to_string(300 * i) + R"(, "y": 0})";
  }
  return R"({"name": "chain", "stations": [)" + stations + R"(], "radius": 100, "start": [-50, 0], "goal": [)" +
         std::to_string(300 * (disks - 1) + 50) + R"(, 0], "uav": {"speed": 10})" +
         (outage.empty() ? std::string() : ", \"outage\": " + outage) + "}";
}

double number(const nlohmann::json& j) { return j.get<double>(); }

// The bridge: the straight line 400 m with one piece (100,0) -> (200,0) of 10 s, within 12 s;
// every solver gives 400 and the bracket closes on it.
TEST(VerifyOutageCli, BridgeIsOptimalWithItsPiece) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", chain_scenario(2));
  const CommandResult r = run_cellfly("verify '" + sc.string() + "' --max-outage 12 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["method"], "outage");
  EXPECT_EQ(doc["verdict"], "optimal-for-sequence");
  EXPECT_NEAR(number(doc["planner_length"]), 400.0, 4e-7);
  ASSERT_EQ(doc["outages"].size(), 1u);
  EXPECT_NEAR(number(doc["outages"][0]["from"][0]), 100.0, 1e-7);
  EXPECT_NEAR(number(doc["outages"][0]["from"][1]), 0.0, 1e-7);
  EXPECT_NEAR(number(doc["outages"][0]["to"][0]), 200.0, 1e-7);
  EXPECT_NEAR(number(doc["outages"][0]["length"]), 100.0, 1e-7);
  EXPECT_NEAR(number(doc["outages"][0]["duration"]), 10.0, 1e-8);
  EXPECT_NEAR(number(doc["outage_max_duration"]), 10.0, 1e-8);
  EXPECT_NEAR(number(doc["outage_total_duration"]), 10.0, 1e-8);
  EXPECT_EQ(number(doc["outage_limits"]["max_duration_s"]), 12.0);
  EXPECT_TRUE(doc["outage_limits"]["total_duration_s"].is_null());
  EXPECT_TRUE(doc["outage_limits_met"].get<bool>());
  EXPECT_EQ(doc["outage_pieces_within_max"], nlohmann::json::array({true}));
  ASSERT_EQ(doc["sequences"].size(), 1u);
  const auto& s = doc["sequences"][0];
  EXPECT_EQ(s["sequence"], nlohmann::json::array({0, 1}));
  for (const char* key : {"exact_length", "ipopt_length", "nlopt_length"}) {
    EXPECT_NEAR(number(s[key]), 400.0, 400.0 * 1e-7) << key;
  }
  ASSERT_EQ(s["solvers"].size(), 3u);
  for (const auto& solver : s["solvers"]) EXPECT_TRUE(solver["success"].get<bool>()) << solver;
  EXPECT_TRUE(s["checks"]["solvers_agree"].get<bool>());
  EXPECT_LE(number(s["lower_bound"]), 400.0);
  EXPECT_GE(number(s["lower_bound"]), 400.0 * (1.0 - 1e-9));
  EXPECT_GE(number(s["upper_bound"]), 400.0 - 1e-9);
  EXPECT_LE(number(doc["global_lower_bound"]), 400.0);
  EXPECT_TRUE(doc["optimal_over_all_sequences"].get<bool>());
  EXPECT_NE(r.err.find("outage 1: (100.0, 0.0) -> (200.0, 0.0)   100.0 m   10.000 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("verdict: optimal-for-sequence"), std::string::npos) << r.err;
}

// Three disks, the total limit from the scenario's key: two pieces of 10 s, 20 s in all
// within 25 s, the straight line 700 m.
TEST(VerifyOutageCli, TotalLimitFromTheScenarioKey) {
  const TempDir dir;
  const auto sc = dir.write("chain.json", chain_scenario(3, R"({"total_duration_s": 25})"));
  const CommandResult r = run_cellfly("verify '" + sc.string() + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["method"], "outage");
  EXPECT_EQ(doc["verdict"], "optimal-for-sequence");
  EXPECT_NEAR(number(doc["planner_length"]), 700.0, 7e-7);
  ASSERT_EQ(doc["outages"].size(), 2u);
  EXPECT_NEAR(number(doc["outages"][0]["from"][0]), 100.0, 1e-7);
  EXPECT_NEAR(number(doc["outages"][0]["to"][0]), 200.0, 1e-7);
  EXPECT_NEAR(number(doc["outages"][1]["from"][0]), 400.0, 1e-7);
  EXPECT_NEAR(number(doc["outages"][1]["to"][0]), 500.0, 1e-7);
  EXPECT_NEAR(number(doc["outage_max_duration"]), 10.0, 1e-8);
  EXPECT_NEAR(number(doc["outage_total_duration"]), 20.0, 1e-8);
  EXPECT_EQ(number(doc["outage_limits"]["total_duration_s"]), 25.0);
  EXPECT_EQ(doc["outage_pieces_within_max"], nlohmann::json::array({true, true}));
  EXPECT_EQ(doc["sequences"][0]["sequence"], nlohmann::json::array({0, 1, 2}));
  for (const char* key : {"exact_length", "ipopt_length", "nlopt_length"}) {
    EXPECT_NEAR(number(doc["sequences"][0][key]), 700.0, 700.0 * 1e-7) << key;
  }
}

// Below the gap there is no mission: verified as infeasible, no pieces.
TEST(VerifyOutageCli, BelowTheGapIsInfeasible) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", chain_scenario(2));
  const CommandResult r = run_cellfly("verify '" + sc.string() + "' --max-outage 9 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_FALSE(doc["feasible"].get<bool>());
  EXPECT_EQ(doc["verdict"], "infeasible");
  EXPECT_TRUE(doc["outages"].empty());
  EXPECT_TRUE(doc["sequences"].empty());
}

TEST(VerifyOutageCli, BadDurationsExitTwoWithOneLine) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", chain_scenario(2));
  for (const std::string& flag : {"--max-outage -1", "--max-outage nan", "--total-outage -0.5", "--total-outage NaN"}) {
    const CommandResult r = run_cellfly("verify '" + sc.string() + "' " + flag);
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << flag << ": " << r.err;
    EXPECT_NE(r.err.find("must be a number of seconds >= 0"), std::string::npos) << r.err;
  }
  const auto bad = dir.write("bad.json", chain_scenario(2, R"({"max_duration_s": -3})"));
  const CommandResult r = run_cellfly("verify '" + bad.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace cellfly::test
