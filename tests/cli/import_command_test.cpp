#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

const std::string kHeader =
    "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,averageSignal\n";
// Three sites on the equator 0.008 degrees (890.6 m) apart; the first has two sectors, and a
// GSM cell sits between the others.
const std::string kLine =
    "LTE,1,1,7,10,0,0,0,600,4,1,1500000000,1700000000,0\n"
    "LTE,1,1,7,11,0,0,0,650,4,1,1500000000,1700000000,0\n"
    "LTE,1,1,7,20,0,0.008,0,600,4,1,1500000000,1700000000,0\n"
    "GSM,1,1,3,30,0,0.012,0,4000,4,1,1500000000,1700000000,0\n"
    "LTE,1,1,7,40,0,0.016,0,600,4,1,1500000000,1700000000,0\n";
// From (-0.003, 0) to (0.019, 0) along the equator: a * 0.022 degrees on WGS84.
const double kEquatorLength = 6378137.0 * 0.022 * std::numbers::pi / 180.0;

nlohmann::json json_of(const std::string& text) { return nlohmann::json::parse(text); }

TEST(ImportCommand, WritesALonLatScenarioWithTheSitesPositions) {
  TempDir dir;
  const auto csv = dir.write("cells.csv", kHeader + kLine);
  const auto out = dir.path() / "net.json";
  const CommandResult r =
      run_cellfly("import opencellid '" + csv.string() + "' --out '" + out.string() + "' --radio LTE --radius 500");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rows read: 5 (after the header line)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("malformed: 0\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("filtered out: 1 by radio, 0 by mcc, 0 by net, 0 by bbox\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kept: 4 cells -> 3 stations (1 co-located cells merged)\n"), std::string::npos) << r.out;
  const nlohmann::json doc = json_of(read_file(out));
  EXPECT_EQ(doc["coordinates"], "lonlat");
  EXPECT_EQ(doc["radius"], 500.0);
  ASSERT_EQ(doc["stations"].size(), 3u);
  EXPECT_EQ(doc["stations"][0]["id"], "LTE-1-1-7-10");
  EXPECT_EQ(doc["stations"][1]["x"], 0.008);
  EXPECT_EQ(doc["stations"][2]["x"], 0.016);
  EXPECT_EQ(doc["stations"][2]["y"], 0.0);
}

TEST(ImportCommand, ImportedFilePlansWithStartAndGoalOnTheCommandLine) {
  TempDir dir;
  const auto csv = dir.write("cells.csv", kHeader + kLine);
  const auto net = dir.path() / "net.json";
  ASSERT_EQ(
      run_cellfly("import opencellid '" + csv.string() + "' --out '" + net.string() + "' --radio LTE --radius 500")
          .exit_code,
      0);
  const CommandResult plan =
      run_cellfly("plan '" + net.string() + "' --method global --start -0.003,0 --goal 0.019,0 --json - 2>/dev/null");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const nlohmann::json doc = json_of(plan.out);
  ASSERT_TRUE(doc["feasible"].get<bool>());
  // The disks overlap along the equator: the straight line, through all three stations.
  EXPECT_NEAR(doc["geodesic_length"].get<double>(), kEquatorLength, 1e-6 * kEquatorLength);
  EXPECT_NEAR(doc["length"].get<double>(), kEquatorLength, 1e-4 * kEquatorLength);
  EXPECT_EQ(doc["sequence_ids"], nlohmann::json({"LTE-1-1-7-10", "LTE-1-1-7-20", "LTE-1-1-7-40"}));

  // The same network read directly by plan --opencellid gives the same path.
  const CommandResult direct =
      run_cellfly("plan --opencellid '" + csv.string() +
                  "' --radio LTE --radius 500 --method global --start -0.003,0 --goal 0.019,0 --json -");
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  EXPECT_NE(direct.err.find("kept: 4 cells -> 3 stations"), std::string::npos) << direct.err;
  const nlohmann::json same = json_of(direct.out);
  EXPECT_DOUBLE_EQ(same["length"].get<double>(), doc["length"].get<double>());
  EXPECT_EQ(same["sequence_ids"], doc["sequence_ids"]);
}

TEST(ImportCommand, HeaderlessGzipWithALinkModel) {
  TempDir dir;
  const auto csv = dir.write("cells.csv", kLine);
  // gzip -n: the compressed file, named .csv.gz as OpenCelliD's per-country files.
  ASSERT_EQ(std::system(("gzip -n '" + csv.string() + "'").c_str()), 0);
  const auto out = dir.path() / "net.json";
  const CommandResult r = run_cellfly("import opencellid '" + csv.string() + ".gz' --out '" + out.string() +
                                      "' --link uma-av --altitude 100 --start 0,0 --goal 0.016,0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rows read: 5 (no header line), gzip\n"), std::string::npos) << r.out;
  const nlohmann::json doc = json_of(read_file(out));
  EXPECT_EQ(doc["link"], nlohmann::json({{"model", "uma-av"}, {"uav_altitude", 100.0}}));
  EXPECT_EQ(doc["stations"].size(), 4u);
  EXPECT_EQ(doc["goal"], nlohmann::json({0.016, 0.0}));
}

TEST(ImportCommand, MalformedRowsAreReportedAndStrictIsExitTwo) {
  TempDir dir;
  const auto csv = dir.write("bad.csv", kHeader + kLine + "LTE,1,1,7,50,0,0.02,abc,600,4,1,1,1,0\n");
  const auto out = dir.path() / "net.json";
  const CommandResult warned =
      run_cellfly("import opencellid '" + csv.string() + "' --out '" + out.string() + "' --radius 500");
  ASSERT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.out.find("malformed: 1\n  line 7: lat \"abc\" is not a finite number\n"), std::string::npos)
      << warned.out;
  std::filesystem::remove(out);
  const CommandResult strict =
      run_cellfly("import opencellid '" + csv.string() + "' --out '" + out.string() + "' --radius 500 --strict");
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_EQ(strict.err, "cellfly: error: " + csv.string() +
                            ": line 7: lat \"abc\" is not a finite number (--strict: malformed rows are errors)\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ImportCommand, NothingLeftIsOneLineAndExitTwo) {
  TempDir dir;
  const auto csv = dir.write("cells.csv", kHeader + kLine);
  const auto out = dir.path() / "net.json";
  const CommandResult r =
      run_cellfly("import opencellid '" + csv.string() + "' --out '" + out.string() + "' --mcc 262");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "cellfly: error: " + csv.string() +
                       ": no station is left: 5 rows read, 0 malformed, filtered out 0 by radio, 5 by mcc, 0 by net, 0 "
                       "by bbox\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ImportCommand, BadOptionsAreExitTwo) {
  TempDir dir;
  const auto csv = dir.write("cells.csv", kHeader + kLine);
  const std::string base = "import opencellid '" + csv.string() + "' --out '" + (dir.path() / "n.json").string() + "' ";
  for (const std::string& bad : {"--radio LTE,WCDMA", "--mcc abc", "--bbox 0,1,2", "--bbox 0,10,1,5",
                                 "--merge-distance -1", "--radius 500 --link uma-av", "--link foo", "--start 1",
                                 "--radius 500 --altitude 100", "--link uma-av --altitude 10"}) {
    const CommandResult r = run_cellfly(base + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << bad << ": " << r.out;
  }
  const CommandResult needs = run_cellfly("plan --opencellid '" + csv.string() + "' --radius 500");
  EXPECT_EQ(needs.exit_code, 2);
  EXPECT_EQ(needs.err, "cellfly: error: --opencellid needs --start LON,LAT and --goal LON,LAT (or --queries FILE)\n");
}

TEST(ImportCommand, GeneratedNetworkImportsWithEverySite) {
  TempDir dir;
  const auto csv = dir.path() / "hex.csv.gz";
  const CommandResult g = run_cellfly(
      "generate --layout hex --stations 400 --seed 3 --format opencellid --origin "
      "10,50 --sectors 3 --out '" +
      csv.string() + "'");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_NE(g.out.find("1200 OpenCelliD cells (400 sites of 3)"), std::string::npos) << g.out;
  const auto out = dir.path() / "hex.json";
  const CommandResult r = run_cellfly("import opencellid '" + csv.string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("kept: 1200 cells -> 400 stations (800 co-located cells merged)\n"), std::string::npos) << r.out;
  // The generator's mission, printed as options, plans on the imported file.
  const std::size_t at = g.out.find("mission: ");
  ASSERT_NE(at, std::string::npos) << g.out;
  const std::string options = g.out.substr(at + 9, g.out.find('\n', at) - at - 9);
  const CommandResult plan = run_cellfly("plan '" + out.string() + "' --method global " + options);
  EXPECT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_NE(plan.out.find("feasible: "), std::string::npos) << plan.out;
}

}  // namespace
}  // namespace cellfly::test
