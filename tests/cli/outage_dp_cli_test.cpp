// `cellfly plan --method outage-dp`: the grid baseline from the command line, and bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"

namespace cellfly::test {
namespace {

// Two disks of radius 100 m with a gap of 100 m, start and goal on the line through the
// centres; the grid of step 25 m from (-100, -100) has points on that line.
std::string dp_bridge_scenario() {
  return R"({"name": "bridge", "stations": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 300, "y": 0}],
             "radius": 100, "start": [-50, 0], "goal": [350, 0], "uav": {"speed": 10}})";
}

TEST(OutageDpCli, CrossesTheGapOnTheGrid) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", dp_bridge_scenario());
  const CommandResult r =
      run_cellfly("plan '" + sc.string() + "' --method outage-dp --grid 25 --max-outage 12 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["method"], "outage-dp");
  EXPECT_TRUE(doc["feasible"].get<bool>());
  EXPECT_NEAR(doc["length"].get<double>(), 400.0, 1e-9);
  ASSERT_EQ(doc["outages"].size(), 1u);
  EXPECT_NEAR(doc["outages"][0]["length"].get<double>(), 100.0, 1e-9);
  EXPECT_TRUE(doc["outage_limits_met"].get<bool>());
  // 9 s is below the gap's 10 s: no path.
  const CommandResult below = run_cellfly("plan '" + sc.string() + "' --method outage-dp --grid 25 --max-outage 9");
  ASSERT_EQ(below.exit_code, 0) << below.err;
  EXPECT_NE(below.out.find("feasible: no (disconnected)"), std::string::npos) << below.out;
}

TEST(OutageDpCli, BadGridExitsTwoWithOneLine) {
  const TempDir dir;
  const auto sc = dir.write("bridge.json", dp_bridge_scenario());
  for (const std::string& flag : {"--grid 0", "--grid -5", "--grid nan", "--grid ten", "--neighbours 4"}) {
    const CommandResult r = run_cellfly("plan '" + sc.string() + "' --method outage-dp --max-outage 12 " + flag);
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << flag << ": " << r.err;
    EXPECT_NE(r.err.find(flag.substr(0, flag.find(' '))), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace cellfly::test
