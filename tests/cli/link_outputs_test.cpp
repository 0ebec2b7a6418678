// Resolved radii in every output, `cellfly link` and --margin-db (docs/cli.md).

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

using nlohmann::json;

// The paper's budget on two stations 1000 m apart: radius sqrt(10^5.41 - 77.5^2) = 501.0323 m.
const char* kLinked = R"({"link": {}, "stations": [[0, 0], [1000, 0]], "start": [-450, 0], "goal": [1450, 0],
  "uav": {"speed": 100, "max_speed": 100}})";
constexpr double kRadius = 501.0323;

TEST(LinkOutputs, PlanVerifyAndCheckJsonCarryTheRadii) {
  TempDir dir;
  const auto sc = dir.write("l.json", kLinked);
  const auto tr = dir.write("t.json", R"({"waypoints": [[-450, 0], [1450, 0]]})");
  for (const std::string& command : {"plan '" + sc.string() + "' --json -", "verify '" + sc.string() + "' --json -",
                                     "check '" + sc.string() + "' '" + tr.string() + "' --json -"}) {
    const CommandResult r = run_cellfly(command);
    ASSERT_EQ(r.exit_code, 0) << command << ": " << r.err;
    const json doc = json::parse(r.out);
    ASSERT_EQ(doc["radii"].size(), 2u) << command;
    EXPECT_NEAR(doc["radii"][0].get<double>(), kRadius, 1e-4) << command;
    EXPECT_NEAR(doc["radii"][1].get<double>(), kRadius, 1e-4) << command;
    EXPECT_NE(r.err.find("(2 stations, radius 501.0 m)"), std::string::npos) << command << ": " << r.err;
  }
}

TEST(LinkOutputs, LinkCommandPrintsTheBudget) {
  TempDir dir;
  const auto sc = dir.write("l.json", R"({"link": {}, "stations": [[0, 0], {"x": 900, "y": 0, "link": {"snr_ref_db": 83}},
      {"x": 1800, "y": 0, "radius": 300}], "start": [0, 0], "goal": [0, 0]})");
  const CommandResult text = run_cellfly("link '" + sc.string() + "'");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("(3 stations, radii 300.0-711.9 m)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("stations with their radius given directly (no link budget): 1"), std::string::npos) << text.out;
  const CommandResult r = run_cellfly("link '" + sc.string() + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  ASSERT_EQ(doc["links"].size(), 2u);
  EXPECT_EQ(doc["links"][0]["model"], "free-space");
  EXPECT_EQ(doc["links"][0]["stations"], 1);
  EXPECT_NEAR(doc["links"][0]["radius"].get<double>(), kRadius, 1e-4);
  EXPECT_NEAR(doc["links"][0]["snr_at_radius_db"].get<double>(), 25.9, 1e-9);  // the threshold holds at the edge
  // 83 dB: sqrt(10^5.71 - 77.5^2) = 711.9376 m.
  EXPECT_NEAR(doc["links"][1]["radius"].get<double>(), 711.9376, 1e-4);
  EXPECT_EQ(doc["stations"][2]["link"], nullptr);
  EXPECT_EQ(doc["stations"][1]["link"], 1);
  EXPECT_EQ(doc["radii"][2], 300.0);
}

TEST(LinkOutputs, MarginShrinksTheRadiiUntilTheNetworkSplits) {
  TempDir dir;
  const auto sc = dir.write("l.json", kLinked);
  // 3 dB: sqrt(10^5.11 - 77.5^2) = 350.4550 m per disk; 700.9 m < 1000 m: disconnected.
  const CommandResult r = run_cellfly("plan '" + sc.string() + "' --margin-db 3 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_NEAR(doc["radii"][0].get<double>(), 350.4550, 1e-4);
  EXPECT_FALSE(doc["feasible"].get<bool>());
  const auto plain = dir.write("p.json", R"({"radius": 500, "stations": [[0, 0]], "start": [0, 0], "goal": [0, 0]})");
  const CommandResult refused = run_cellfly("plan '" + plain.string() + "' --margin-db 3");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.err, "cellfly: error: " + plain.string() +
                             ": an SNR margin of 3 dB needs a link budget, but g0 (stations[0]) has its radius given directly\n");
}

}  // namespace
}  // namespace cellfly::test
