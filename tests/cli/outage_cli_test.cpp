// `cellfly plan` with outage limits: the flags, the scenario key, the JSON fields, bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"

namespace cellfly::test {
namespace {

// Two disks of radius 100 m with a gap of 100 m between them: at 10 m/s the gap
// takes 10 s.
std::string bridge_scenario(const std::string& outage = "") {
  return R"({"name": "bridge", "stations": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 300, "y": 0}],
             "radius": 100, "start": [-50, 0], "goal": [350, 0], "uav": {"speed": 10})" +
         (outage.empty() ? std::string() : ", \"outage\": " + outage) + "}";
}

TEST(OutageCli, MaxOutageSelectsTheMethodAndCrossesTheGap) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", bridge_scenario());
  const CommandResult r = run_cellfly("plan '" + sc.string() + "' --max-outage 12 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["method"], "outage");
  EXPECT_TRUE(doc["feasible"].get<bool>());
  EXPECT_NEAR(doc["length"].get<double>(), 400.0, 4e-7);
  ASSERT_EQ(doc["outages"].size(), 1u);
  EXPECT_NEAR(doc["outages"][0]["from"][0].get<double>(), 100.0, 1e-7);
  EXPECT_NEAR(doc["outages"][0]["to"][0].get<double>(), 200.0, 1e-7);
  EXPECT_NEAR(doc["outages"][0]["length"].get<double>(), 100.0, 1e-7);
  EXPECT_NEAR(doc["outages"][0]["duration"].get<double>(), 10.0, 1e-8);
  EXPECT_NEAR(doc["outage_max_duration"].get<double>(), 10.0, 1e-8);
  EXPECT_NEAR(doc["outage_total_duration"].get<double>(), 10.0, 1e-8);
  EXPECT_EQ(doc["outage_limits"]["max_duration_s"].get<double>(), 12.0);
  EXPECT_TRUE(doc["outage_limits"]["total_duration_s"].is_null());
  EXPECT_TRUE(doc["outage_limits_met"].get<bool>());
  EXPECT_NE(r.err.find("outage 1: (100.0, 0.0) -> (200.0, 0.0)"), std::string::npos) << r.err;
}

TEST(OutageCli, BelowTheGapIsDisconnected) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", bridge_scenario());
  const CommandResult r = run_cellfly("plan '" + sc.string() + "' --total-outage 9 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_FALSE(doc["feasible"].get<bool>());
  EXPECT_EQ(doc["status"], "disconnected");
  EXPECT_TRUE(doc["outages"].empty());
}

TEST(OutageCli, ScenarioKeyAndSvgDashes) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", bridge_scenario(R"({"total_duration_s": 11})"));
  const auto svg = dir.path() / "plan.svg";
  const CommandResult r = run_cellfly("plan '" + sc.string() + "' --svg '" + svg.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("method: outage"), std::string::npos) << "the file's limits select the method: " << r.out;
  EXPECT_NE(r.out.find("feasible: yes   length: 400.0 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("outage limits: max none, total 11"), std::string::npos) << r.out;
  EXPECT_NE(read_file(svg).find("stroke-dasharray"), std::string::npos);
  // Without a limit the method is today's coverage-only problem: no mission here.
  const auto plain = dir.write("plain.json", bridge_scenario());
  const CommandResult p = run_cellfly("plan '" + plain.string() + "' --method outage");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.out.find("feasible: no (disconnected)"), std::string::npos) << p.out;
}

TEST(OutageCli, BadDurationsExitTwoWithOneLine) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", bridge_scenario());
  for (const std::string& flag : {"--max-outage -1", "--max-outage nan", "--total-outage inf", "--total-outage 3s"}) {
    const CommandResult r = run_cellfly("plan '" + sc.string() + "' " + flag);
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << flag << ": " << r.err;
    EXPECT_NE(r.err.find("must be a number of seconds >= 0"), std::string::npos) << r.err;
  }
  const CommandResult other = run_cellfly("plan '" + sc.string() + "' --method visibility --max-outage 3");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_EQ(std::count(other.err.begin(), other.err.end(), '\n'), 1) << other.err;
  EXPECT_NE(other.err.find("--max-outage needs --method outage, outage-dp or paper, got --method visibility"),
            std::string::npos)
      << other.err;
  for (const std::string& outage :
       {R"({"max_duration_s": -2})", R"({"max_duration_s": "5"})", R"({"max_s": 5})", R"([5])"}) {
    const auto bad = dir.write("bad.json", bridge_scenario(outage));
    const CommandResult r = run_cellfly("plan '" + bad.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << outage;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << outage << ": " << r.err;
    EXPECT_NE(r.err.find("outage"), std::string::npos) << r.err;
  }
}

// `cellfly check` of the straight line across the gap: one outage of 10 s, within 12, not 9.
TEST(OutageCli, CheckReportsOutagePiecesAgainstLimits) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", bridge_scenario());
  const auto path = dir.write("line.csv", "x,y\n-50,0\n350,0\n");
  const CommandResult met = run_cellfly("check '" + sc.string() + "' '" + path.string() + "' --max-outage 12 --json -");
  ASSERT_EQ(met.exit_code, 0) << met.err;
  EXPECT_NE(met.err.find("limits met"), std::string::npos) << met.err;
  const auto doc = nlohmann::json::parse(met.out);
  ASSERT_EQ(doc["outages"].size(), 1u);
  EXPECT_NEAR(doc["outages"][0]["length"].get<double>(), 100.0, 1e-7);
  EXPECT_TRUE(doc["outage_limits_met"].get<bool>());
  const CommandResult not_met = run_cellfly("check '" + sc.string() + "' '" + path.string() + "' --total-outage 9");
  ASSERT_EQ(not_met.exit_code, 0) << not_met.err;
  EXPECT_NE(not_met.out.find("limits NOT met"), std::string::npos) << not_met.out;
  EXPECT_NE(not_met.out.find("outage 1: (100.0, 0.0) -> (200.0, 0.0)   100.0 m   10.000 s"), std::string::npos)
      << not_met.out;
}

}  // namespace
}  // namespace cellfly::test
