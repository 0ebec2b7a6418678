#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include "cellfly/core/input/opencellid.hpp"
#include "cellfly/core/input/opencellid_scenario.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/scenario_json.hpp"

namespace cellfly::core {
namespace {

const std::string kHeader =
    "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,averageSignal\n";
// Lines 2-7 of the headed file: a site of three LTE sectors (two at one point, one about a
// metre away), a GSM cell, an NR cell of operator 2 with an empty unit, a UMTS cell of MCC 228.
const std::string kRows =
    "LTE,262,1,4711,100,0,8.5,47.3,1200,5,1,1500000000,1700000000,0\n"
    "LTE,262,1,4711,101,0,8.5,47.3,900,3,1,1500000000,1700000000,-95\n"
    "LTE,262,1,4711,102,0,8.50001,47.30001,0,3,1,1500000000,1700000000,0\n"
    "GSM,262,1,10,200,0,8.6,47.3,3000,12,1,1500000000,1700000000,0\n"
    "NR,262,2,4711,300,,8.52,47.31,500,2,0,1500000000,1700000000,\n"
    "UMTS,228,1,5,400,17,9.0,47.0,2500,7,1,1500000000,1700000000,0\n";

class TempFiles {
 public:
  TempFiles() {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() / ("cellfly-ocid-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
  }
  ~TempFiles() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  std::filesystem::path write_gzip(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    gzFile gz = gzopen(p.string().c_str(), "wb");
    EXPECT_NE(gz, nullptr);
    EXPECT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
    gzclose(gz);
    return p;
  }

  std::filesystem::path dir_path(const std::string& name) const { return dir_ / name; }

 private:
  std::filesystem::path dir_;
};

void expect_the_four_sites(const CellNetwork& n) {
  ASSERT_EQ(n.sites.size(), 4u);
  EXPECT_EQ(n.sites[0].id, "LTE-262-1-4711-100");
  EXPECT_EQ(n.sites[0].cells, 3u);
  EXPECT_EQ(n.sites[0].max_range_m, 1200u);
  // The mean of 8.5, 8.5, 8.50001 and of 47.3, 47.3, 47.30001.
  EXPECT_NEAR(n.sites[0].lonlat.x(), 8.5 + 0.00001 / 3.0, 1e-12);
  EXPECT_NEAR(n.sites[0].lonlat.y(), 47.3 + 0.00001 / 3.0, 1e-12);
  EXPECT_EQ(n.sites[1].id, "GSM-262-1-10-200");
  EXPECT_EQ(n.sites[1].lonlat, Vec2(8.6, 47.3));
  EXPECT_EQ(n.sites[2].id, "NR-262-2-4711-300");
  EXPECT_EQ(n.sites[2].lonlat, Vec2(8.52, 47.31));
  EXPECT_EQ(n.sites[3].id, "UMTS-228-1-5-400");
  EXPECT_EQ(n.sites[3].lonlat, Vec2(9.0, 47.0));
  EXPECT_EQ(n.report.rows, 6u);
  EXPECT_EQ(n.report.kept, 6u);
  EXPECT_EQ(n.report.merged, 2u);
  EXPECT_EQ(n.report.malformed, 0u);
}

TEST(OpenCellid, HeaderedFileMergesTheSectorsOfASite) {
  TempFiles files;
  const CellNetwork n = read_opencellid(files.write("cells.csv", kHeader + kRows));
  expect_the_four_sites(n);
  EXPECT_TRUE(n.report.header);
  EXPECT_FALSE(n.report.compressed);
}

TEST(OpenCellid, HeaderlessFileAsThePerCountryFilesAre) {
  TempFiles files;
  const CellNetwork n = read_opencellid(files.write("262.csv", kRows));
  expect_the_four_sites(n);
  EXPECT_FALSE(n.report.header);
}

TEST(OpenCellid, GzipIsToldByItsMagicBytesNotItsName) {
  TempFiles files;
  const CellNetwork n = read_opencellid(files.write_gzip("cells.csv", kHeader + kRows));
  expect_the_four_sites(n);
  EXPECT_TRUE(n.report.compressed);
  EXPECT_TRUE(n.report.header);
  // Over a megabyte of rows: lines cross zlib's and the reader's chunks.
  std::string many;
  for (int i = 0; i < 20000; ++i) {  // a 200 x 100 grid, half a degree apart
    many += "LTE,1,1,1," + std::to_string(i) + ",0," + std::to_string(-90 + (i % 200) * 0.5 + 0.25) + "," +
            std::to_string((i / 200) * 0.5) + ",0,1,1,1,1,0\n";
  }
  const CellNetwork big = read_opencellid(files.write_gzip("many.gz", many));
  ASSERT_EQ(big.sites.size(), 20000u);
  EXPECT_EQ(big.sites[12345].lonlat, Vec2(-17.25, 30.5));  // 12345 = 61 * 200 + 145
  EXPECT_EQ(big.sites[12345].id, "LTE-1-1-1-12345");
}

TEST(OpenCellid, TruncatedGzipIsAnError) {
  TempFiles files;
  const auto whole = files.write_gzip("whole.gz", kHeader + kRows);
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto cut = files.write("cut.gz", bytes.substr(0, bytes.size() / 2));
  try {
    (void)read_opencellid(cut);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), cut.string() + ": not a valid gzip stream (unexpected end of file)");
  }
}

TEST(OpenCellid, EachFilterCountsTheRowsItDrops) {
  TempFiles files;
  const auto path = files.write("cells.csv", kHeader + kRows);
  OpenCellidOptions o;
  o.filter.radios = {Radio::Lte, Radio::Nr};
  CellNetwork n = read_opencellid(path, o);
  EXPECT_EQ(n.report.filtered_radio, 2u);  // GSM, UMTS
  ASSERT_EQ(n.sites.size(), 2u);
  EXPECT_EQ(n.sites[1].id, "NR-262-2-4711-300");

  o = {};
  o.filter.mcc = {262};
  n = read_opencellid(path, o);
  EXPECT_EQ(n.report.filtered_mcc, 1u);  // UMTS 228
  EXPECT_EQ(n.sites.size(), 3u);

  o = {};
  o.filter.net = {1};
  n = read_opencellid(path, o);
  EXPECT_EQ(n.report.filtered_net, 1u);  // NR of net 2
  EXPECT_EQ(n.sites.size(), 3u);

  o = {};
  o.filter.bbox = LonLatBox{8.4, 47.2, 8.55, 47.35};
  n = read_opencellid(path, o);
  EXPECT_EQ(n.report.filtered_bbox, 2u);  // 8.6 and 9.0 east of 8.55
  ASSERT_EQ(n.sites.size(), 2u);
  EXPECT_EQ(n.sites[0].cells, 3u);

  // A row goes to the first filter that drops it: the UMTS cell fails radio and mcc.
  o = {};
  o.filter.radios = {Radio::Lte};
  o.filter.mcc = {262};
  n = read_opencellid(path, o);
  EXPECT_EQ(n.report.filtered_radio, 3u);
  EXPECT_EQ(n.report.filtered_mcc, 0u);
  EXPECT_EQ(n.report.kept, 3u);
}

TEST(OpenCellid, BoxAcrossTheAntimeridian) {
  const LonLatBox box{170.0, -10.0, -170.0, 10.0};
  EXPECT_TRUE(box.contains({179.0, 0.0}));
  EXPECT_TRUE(box.contains({-175.0, 5.0}));
  EXPECT_FALSE(box.contains({0.0, 0.0}));
  EXPECT_FALSE(box.contains({175.0, 11.0}));
}

TEST(OpenCellid, MergeDistanceIsGreatCircleMetres) {
  TempFiles files;
  // 0.00036 degrees of latitude: 40.03 m on the sphere of radius 6371008.8 m.
  const auto path = files.write("pair.csv",
                                "LTE,1,1,1,1,0,0,0,0,1,1,1,1,0\n"
                                "LTE,1,1,1,2,0,0,0.00036,0,1,1,1,1,0\n");
  for (const auto& [distance, sites] :
       {std::pair{50.0, 1u}, std::pair{40.1, 1u}, std::pair{40.0, 2u}, std::pair{0.0, 2u}}) {
    OpenCellidOptions o;
    o.merge_distance_m = distance;
    EXPECT_EQ(read_opencellid(path, o).sites.size(), sites) << distance;
  }
  OpenCellidOptions identical;
  identical.merge_distance_m = 0.0;
  const CellNetwork n = read_opencellid(files.write("cells.csv", kRows), identical);
  ASSERT_EQ(n.sites.size(), 5u);  // the sector a metre away is its own station
  EXPECT_EQ(n.sites[0].cells, 2u);
  EXPECT_EQ(n.sites[0].lonlat, Vec2(8.5, 47.3));
  EXPECT_EQ(n.sites[1].lonlat, Vec2(8.50001, 47.30001));
}

TEST(OpenCellid, MergingDoesNotChainAlongARowOfCells) {
  TempFiles files;
  // Cells every 30 m going north: each joins the site of a founder at most 50 m away, so
  // founders at 0, 60, 120 m and sites of two cells.
  std::string rows;
  for (int i = 0; i < 6; ++i) {
    rows += "LTE,1,1,1," + std::to_string(i) + ",0,0," + std::to_string(i * 0.00027) + ",0,1,1,1,1,0\n";
  }
  const CellNetwork n = read_opencellid(files.write("row.csv", rows));
  ASSERT_EQ(n.sites.size(), 3u);
  for (const CellSite& s : n.sites) EXPECT_EQ(s.cells, 2u);
  EXPECT_NEAR(n.sites[1].lonlat.y(), 2.5 * 0.00027, 1e-15);
}

TEST(OpenCellid, MalformedRowsAreCountedWithTheirLineNumbers) {
  TempFiles files;
  const std::string text = kHeader +                                           // line 1
                           "LTE,262,1,4711,100,0,8.5,47.3,1200,5,1,1,1,0\n"    // 2: good
                           "LTE,262,1,4711,101,0,8.5,47.3,1200,5,1,1,1\n"      // 3: 13 fields
                           "WCDMA,262,1,4711,102,0,8.5,47.3,1200,5,1,1,1,0\n"  // 4: radio
                           "LTE,262,1,4711,103,0,abc,47.3,1200,5,1,1,1,0\n"    // 5: lon
                           "\n"                                                // 6: blank, skipped
                           "LTE,262,1,4711,104,0,8.5,95,1200,5,1,1,1,0\n"      // 7: lat
                           "LTE,-262,1,4711,105,0,8.5,47.3,1200,5,1,1,1,0\n"   // 8: mcc
                           "LTE,262,1,4711,100,0,8.7,47.3,1200,5,1,1,1,0\n"    // 9: repeats line 2
                           "LTE,262,1,4711,106,0,nan,47.3,1200,5,1,1,1,0\n"    // 10: lon NaN
                           "LTE,262,1,4711,107,0,8.51,47.3,1200,5,1,1,1,0\n";  // 11: good
  const CellNetwork n = read_opencellid(files.write("bad.csv", text));
  EXPECT_EQ(n.report.rows, 9u);
  EXPECT_EQ(n.report.malformed, 7u);
  EXPECT_EQ(n.report.kept, 2u);
  ASSERT_EQ(n.report.bad_rows.size(), kMaxListedBadRows);
  EXPECT_EQ(n.report.bad_rows[0], "line 3: 13 fields, expected 14");
  EXPECT_EQ(n.report.bad_rows[1], "line 4: radio \"WCDMA\" is not one of GSM, UMTS, CDMA, LTE, NR");
  EXPECT_EQ(n.report.bad_rows[2], "line 5: lon \"abc\" is not a finite number");
  EXPECT_EQ(n.report.bad_rows[3], "line 7: lat \"95\" is out of range (-90, 90)");
  EXPECT_EQ(n.report.bad_rows[4], "line 8: mcc \"-262\" is not a non-negative integer");
  const std::string report = report_text(n.report);
  EXPECT_NE(report.find("malformed: 7\n"), std::string::npos) << report;
  EXPECT_NE(report.find("  ... and 2 more\n"), std::string::npos) << report;

  OpenCellidOptions strict;
  strict.strict = true;
  try {
    (void)read_opencellid(files.dir_path("bad.csv"), strict);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), files.dir_path("bad.csv").string() +
                                         ": line 3: 13 fields, expected 14 (--strict: malformed rows are errors)");
  }
}

TEST(OpenCellid, RepeatedCellsAndNaNAreMalformed) {
  TempFiles files;
  const CellNetwork n = read_opencellid(files.write("rep.csv",
                                                    "LTE,262,1,4711,100,0,8.5,47.3,1200,5,1,1,1,0\n"
                                                    "LTE,262,1,4711,100,0,8.7,47.3,1200,5,1,1,1,0\n"
                                                    "LTE,262,1,4711,106,0,nan,47.3,1200,5,1,1,1,0\n"
                                                    "LTE,262,1,4711,107,0,8.5,47.3,1200,x,1,1,1,0\n"));
  ASSERT_EQ(n.report.bad_rows.size(), 3u);
  EXPECT_EQ(n.report.bad_rows[0], "line 2: cell LTE-262-1-4711-100 repeats line 1");
  EXPECT_EQ(n.report.bad_rows[1], "line 3: lon \"nan\" is not a finite number");
  EXPECT_EQ(n.report.bad_rows[2], "line 4: samples \"x\" is not a non-negative integer");
  EXPECT_EQ(n.sites.size(), 1u);
}

TEST(OpenCellid, AHeaderWithOtherColumnsIsAnError) {
  TempFiles files;
  const auto path = files.write("other.csv", "radio,mcc,net,lon,lat\nLTE,1,1,0,0\n");
  EXPECT_THROW((void)read_opencellid(path), ScenarioError);
}

TEST(OpenCellid, ScenarioHasTheCellsPositionsAndTheLinkRadius) {
  TempFiles files;
  const CellNetwork n = read_opencellid(files.write("cells.csv", kHeader + kRows));
  ImportCoverage coverage;  // the free-space default budget
  const Scenario sc = cell_network_scenario(n, coverage, {}, "cells", "cells.csv");
  ASSERT_EQ(sc.stations.size(), 4u);
  ASSERT_TRUE(sc.projection.has_value());
  // The paper's budget: sqrt(10^((80 - 25.9) / 10) - (90 - 12.5)^2).
  const double radius = std::sqrt(std::pow(10.0, (80.0 - 25.9) / 10.0) - 77.5 * 77.5);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(sc.stations[i].id, n.sites[i].id);
    EXPECT_NEAR(sc.stations[i].radius, radius, 1e-9 * radius);
    EXPECT_EQ(sc.stations[i].link, 0);
    const Vec2 back = sc.projection->to_lonlat(sc.stations[i].position);
    EXPECT_NEAR(back.x(), n.sites[i].lonlat.x(), 1e-10);
    EXPECT_NEAR(back.y(), n.sites[i].lonlat.y(), 1e-10);
  }
  // Start and goal default to the first station's position.
  EXPECT_LT((sc.start - sc.stations[0].position).norm(), 1e-6);
  EXPECT_LT((sc.goal - sc.stations[0].position).norm(), 1e-6);

  // The file written loads into the same scenario.
  const ImportMission mission{Vec2(8.49, 47.3), Vec2(8.53, 47.31)};
  const Scenario from_file = parse_scenario(cell_network_json(n, coverage, mission, "cells", "test"), "cells.json");
  const Scenario direct = cell_network_scenario(n, coverage, mission, "cells", "cells.csv");
  ASSERT_EQ(from_file.stations.size(), direct.stations.size());
  for (std::size_t i = 0; i < direct.stations.size(); ++i) {
    EXPECT_EQ(from_file.stations[i].id, direct.stations[i].id);
    EXPECT_EQ(from_file.stations[i].position, direct.stations[i].position);
    EXPECT_EQ(from_file.stations[i].radius, direct.stations[i].radius);
  }
  EXPECT_EQ(from_file.start, direct.start);
  EXPECT_EQ(from_file.goal, direct.goal);
  EXPECT_NEAR(from_file.projection->to_lonlat(from_file.goal).x(), 8.53, 1e-10);
}

TEST(OpenCellid, RangeAsRadiusIsAnOptIn) {
  TempFiles files;
  OpenCellidOptions o;
  o.filter.require_range = true;
  const CellNetwork n = read_opencellid(files.write("cells.csv", kHeader + kRows), o);
  EXPECT_EQ(n.report.filtered_range, 1u);  // line 4, range 0
  ImportCoverage coverage;
  coverage.range_as_radius = true;
  const Scenario sc = cell_network_scenario(n, coverage, {}, "cells", "cells.csv");
  ASSERT_EQ(sc.stations.size(), 4u);
  EXPECT_EQ(sc.stations[0].radius, 1200.0);  // the larger of 1200 and 900
  EXPECT_EQ(sc.stations[1].radius, 3000.0);
  EXPECT_EQ(sc.stations[0].link, -1);
  const Scenario from_file = parse_scenario(cell_network_json(n, coverage, {}, "cells", "test"), "cells.json");
  EXPECT_EQ(from_file.stations[3].radius, 2500.0);

  ImportCoverage fixed;
  fixed.radius = 750.0;
  EXPECT_EQ(cell_network_scenario(n, fixed, {}, "cells", "cells.csv").stations[2].radius, 750.0);
}

TEST(OpenCellid, NoStationLeftIsOneClearError) {
  TempFiles files;
  OpenCellidOptions o;
  o.filter.mcc = {999};
  const CellNetwork n = read_opencellid(files.write("cells.csv", kHeader + kRows), o);
  EXPECT_TRUE(n.sites.empty());
  try {
    (void)cell_network_scenario(n, {}, {}, "cells", "cells.csv");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cells.csv: no station is left: 6 rows read, 0 malformed, filtered out 0 by radio, 6 by mcc, 0 by net, "
              "0 by bbox");
  }
}

TEST(OpenCellid, AnInvalidLinkIsTheLoadersMessage) {
  TempFiles files;
  const CellNetwork n = read_opencellid(files.write("cells.csv", kRows));
  ImportCoverage c;
  c.link = {{"model", "uma-av"}, {"uav_altitude", 10.0}};
  try {
    (void)cell_network_scenario(n, c, {}, "cells", "cells.csv");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the link options: link: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace cellfly::core
