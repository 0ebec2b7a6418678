// Resolved radii in every output, `cellfly link`, --margin-db and --timeseries (docs/cli.md).

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

using nlohmann::json;

// The paper's budget on two stations 1000 m apart: radius sqrt(10^5.41 - 77.5^2) = 501.0323 m.
const char* kLinked = R"({"link": {}, "stations": [[0, 0], [1000, 0]], "start": [-450, 0], "goal": [1450, 0],
  "uav": {"speed": 100, "max_speed": 100}})";
constexpr double kRadius = 501.0323;

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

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
  const auto sc =
      dir.write("l.json", R"({"link": {}, "stations": [[0, 0], {"x": 900, "y": 0, "link": {"snr_ref_db": 83}},
      {"x": 1800, "y": 0, "radius": 300}], "start": [0, 0], "goal": [0, 0]})");
  const CommandResult text = run_cellfly("link '" + sc.string() + "'");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("(3 stations, radii 300.0-711.9 m)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("stations with their radius given directly (no link budget): 1"), std::string::npos)
      << text.out;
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
  EXPECT_EQ(refused.err,
            "cellfly: error: " + plain.string() +
                ": an SNR margin of 3 dB needs a link budget, but g0 (stations[0]) has its radius given directly\n");
}

TEST(LinkOutputs, TimeseriesSamplesEverySecondAndEndsAtTheGoal) {
  TempDir dir;
  const auto sc = dir.write("l.json", kLinked);
  const auto csv = dir.path() / "ts.csv";
  const CommandResult r = run_cellfly("plan '" + sc.string() + "' --timeseries '" + csv.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(read_file(csv));
  ASSERT_EQ(rows.size(), 21u);  // header, t = 0..18 s, the goal at 1900 m / 100 m/s = 19 s
  EXPECT_EQ(rows[0], (std::vector<std::string>{"t", "x", "y", "lon", "lat", "serving_station", "distance_m", "snr_db",
                                               "margin_db"}));
  for (std::size_t k = 0; k < 20; ++k) {
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.size(), 9u);
    const double x = -450.0 + 100.0 * static_cast<double>(k);  // the straight path at 100 m/s
    EXPECT_DOUBLE_EQ(std::stod(row[0]), static_cast<double>(k));
    EXPECT_NEAR(std::stod(row[1]), x, 1e-9);
    EXPECT_NEAR(std::stod(row[2]), 0.0, 1e-9);
    EXPECT_EQ(row[3], "");  // planar scenario: no lon/lat
    EXPECT_EQ(row[4], "");
    // The handover lies in the lens 498.97 <= x <= 501.03, between the samples at 450 and 550.
    const bool first = x < 500.0;
    EXPECT_EQ(row[5], first ? "g0" : "g1") << "t = " << k;
    const double d = first ? std::abs(x) : std::abs(x - 1000.0);
    EXPECT_NEAR(std::stod(row[6]), d, 1e-9);
    // snr = 80 - 10 log10(d^2 + 77.5^2); at d = 450: 80 - 10 log10(208506.25) = 26.80881 dB.
    const double snr = 80.0 - 10.0 * std::log10(d * d + 77.5 * 77.5);
    EXPECT_NEAR(std::stod(row[7]), snr, 1e-9);
    EXPECT_NEAR(std::stod(row[8]), snr - 25.9, 1e-9);
  }
  EXPECT_NEAR(std::stod(rows[1][7]), 26.80881, 1e-5);
}

TEST(LinkOutputs, TimeseriesWithoutLinkBudgetsLeavesSnrEmpty) {
  TempDir dir;
  const auto sc = dir.write(
      "r.json", R"({"radius": 1, "stations": [[0, 0]], "start": [-0.5, 0], "goal": [0.5, 0], "uav": {"speed": 0.4}})");
  const auto csv = dir.path() / "ts.csv";
  const CommandResult r = run_cellfly("plan '" + sc.string() + "' --timeseries '" + csv.string() + "' --dt 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(read_file(csv));
  ASSERT_EQ(rows.size(), 7u);  // t = 0, 0.5, 1, 1.5, 2 and the goal at 1 m / 0.4 m/s = 2.5 s
  EXPECT_EQ(rows[6][0], "2.5");
  EXPECT_EQ(rows[6][1], "0.5");
  EXPECT_NEAR(std::stod(rows[3][6]), 0.1, 1e-12);  // at t = 1 s the UAV is at x = -0.5 + 0.4 = -0.1
  EXPECT_EQ(rows[3][5], "g0");
  EXPECT_EQ(rows[3][7], "");
  EXPECT_EQ(rows[3][8], "");
}

TEST(LinkOutputs, VerifyWritesThePlansTimeseriesAndQueriesRefuseIt) {
  TempDir dir;
  const auto sc = dir.write("l.json", kLinked);
  const auto planned = dir.path() / "plan.csv";
  const auto verified = dir.path() / "verify.csv";
  ASSERT_EQ(run_cellfly("plan '" + sc.string() + "' --timeseries '" + planned.string() + "'").exit_code, 0);
  const CommandResult r = run_cellfly("verify '" + sc.string() + "' --timeseries '" + verified.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(verified), read_file(planned));  // the same paper plan, sampled the same way
  const auto q = dir.write("q.json", R"([{"start": [-450, 0], "goal": [1450, 0]}])");
  const CommandResult several = run_cellfly("plan '" + sc.string() + "' --queries '" + q.string() + "' --timeseries '" +
                                            (dir.path() / "q.csv").string() + "'");
  EXPECT_EQ(several.exit_code, 2);
  EXPECT_EQ(several.err, "cellfly: error: --timeseries samples one flight: it does not apply to several queries\n");
}

}  // namespace
}  // namespace cellfly::test
