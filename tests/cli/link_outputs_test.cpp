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

TEST(LinkOutputs, CheckWritesTheTrajectorysTimeseriesAlsoOutsideTheCoverage) {
  TempDir dir;
  const auto sc = dir.write("l.json", kLinked);
  // Straight north from g0 at 100 m/s for 700 m: it leaves g0's 501.03 m disk after 5 s.
  const auto tr = dir.write("t.json", R"({"waypoints": [[0, 0], [0, 700]]})");
  const auto csv = dir.path() / "ts.csv";
  const CommandResult r =
      run_cellfly("check '" + sc.string() + "' '" + tr.string() + "' --timeseries '" + csv.string() + "' --dt 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(read_file(csv));
  ASSERT_EQ(rows.size(), 9u);  // header, t = 0..7 s (the goal at 700 m / 100 m/s = 7 s)
  EXPECT_EQ(rows[0][0], "t");
  for (std::size_t k = 0; k < 8; ++k) {
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.size(), 9u);
    const double y = 100.0 * static_cast<double>(k);
    EXPECT_DOUBLE_EQ(std::stod(row[0]), static_cast<double>(k));
    EXPECT_NEAR(std::stod(row[1]), 0.0, 1e-9);
    EXPECT_NEAR(std::stod(row[2]), y, 1e-9);
    // g0 has the least power distance: y^2 - R^2 against 1000^2 + y^2 - R^2 for g1.
    EXPECT_EQ(row[5], "g0");
    EXPECT_NEAR(std::stod(row[6]), y, 1e-9);
    const double snr = 80.0 - 10.0 * std::log10(y * y + 77.5 * 77.5);
    EXPECT_NEAR(std::stod(row[7]), snr, 1e-9);
    EXPECT_NEAR(std::stod(row[8]), snr - 25.9, 1e-9);
  }
  // At 600 m, outside the disk: 80 - 10 log10(360000 + 6006.25) = 80 - 55.63488 = 24.36511 dB, 1.53489 dB short.
  EXPECT_NEAR(std::stod(rows[7][8]), -1.53489, 1e-5);
}

TEST(LinkOutputs, CheckTimeseriesOfALonLatTrajectoryHasItsLonLat) {
  TempDir dir;
  // One station at the projection's centre (every point of the file is there); the trajectory
  // runs 0.009 degrees north along its meridian.
  const auto sc = dir.write("ll.json", R"({"coordinates": "lonlat", "link": {}, "stations": [[8.5, 47.3]],
      "start": [8.5, 47.3], "goal": [8.5, 47.3], "uav": {"speed": 100, "max_speed": 100}})");
  const auto tr = dir.write("t.json", R"({"waypoints": [[8.5, 47.3], [8.5, 47.309]]})");
  const auto csv = dir.path() / "ts.csv";
  const CommandResult r =
      run_cellfly("check '" + sc.string() + "' '" + tr.string() + "' --timeseries '" + csv.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(read_file(csv));
  // WGS84 meridian radius of curvature M = a (1 - e^2) / (1 - e^2 sin^2 lat)^1.5; the projection
  // has scale 1 at its centre (1 + 2e-8 within 1 km), so y metres north is y / M radians of
  // latitude, M taken half-way (M changes by 2e-6 relative over the 1 km).
  const double a = 6378137.0;
  const double e2 = 0.00669437999014;
  const auto meridian_radius = [&](double lat_deg) {
    const double s = std::sin(lat_deg * M_PI / 180.0);
    return a * (1.0 - e2) / std::pow(1.0 - e2 * s * s, 1.5);
  };
  // The whole trajectory: 0.009 degrees at M(47.3045) = 6369.96 km is 1000.59 m: header, t = 0..10 s, the goal.
  const double length = meridian_radius(47.3045) * 0.009 * M_PI / 180.0;
  ASSERT_EQ(rows.size(), 13u) << length;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const auto& row = rows[k];
    ASSERT_EQ(row.size(), 9u);
    const double y = std::stod(row[2]);
    EXPECT_NEAR(y, k + 1 < rows.size() ? 100.0 * static_cast<double>(k - 1) : length, 1e-4);
    EXPECT_NEAR(std::stod(row[1]), 0.0, 1e-6);   // on the central meridian
    EXPECT_NEAR(std::stod(row[3]), 8.5, 1e-10);  // lon
    const double lat = 47.3 + y / meridian_radius(47.3 + y / 2.0 / 111'200.0) * 180.0 / M_PI;
    EXPECT_NEAR(std::stod(row[4]), lat, 1e-8) << "row " << k;  // 1e-8 degrees is 1.1 mm
    EXPECT_NEAR(std::stod(row[6]), y, 1e-4);
  }
  EXPECT_NEAR(std::stod(rows.back()[4]), 47.309, 1e-9);
}

}  // namespace
}  // namespace cellfly::test
