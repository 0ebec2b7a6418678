#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "cellfly/verify/campaign/campaign_row.hpp"

namespace cellfly::verify {
namespace {

CampaignRow row(std::size_t instance, const std::string& method, std::optional<double> length) {
  CampaignRow r;
  r.instance = instance;
  r.seed = 1000 + instance;
  r.stations = 10;
  r.layout = "uniform";
  r.method = method;
  r.status = length ? "planned" : "disconnected";
  r.feasible = length.has_value();
  r.length = length;
  r.iterations = 3;
  r.sequences = 2;
  r.time_s = 0.25;
  return r;
}

TEST(CampaignRow, CsvLineRoundTripsExactly) {
  CampaignRow r = row(17, "paper", 1673.7152558454486);
  r.seed = 18446744073709551615ULL;
  r.gap = 1.0 / 3.0;
  r.certified_gap = 2.5e-13;
  r.time_s = 0.1 + 0.2;
  const std::string line = to_csv_line(r);
  EXPECT_EQ(line,
            "17,18446744073709551615,10,uniform,paper,planned,1,1673.7152558454486,0.3333333333333333,2.5e-13,3,2,"
            ",,,,0.30000000000000004");
  const CampaignRow back = parse_csv_line(line);
  EXPECT_TRUE(back.same_result(r));
  EXPECT_EQ(back.gap, r.gap);
  EXPECT_EQ(back.time_s, r.time_s);
  EXPECT_EQ(to_csv_line(back), line);
}

TEST(CampaignRow, EmptyFieldsForMissingValues) {
  CampaignRow r = row(2, "global", std::nullopt);
  r.feasible.reset();
  r.status = "limit";
  const std::string line = to_csv_line(r);
  EXPECT_EQ(line, "2,1002,10,uniform,global,limit,,,,,3,2,,,,,0.25");
  const CampaignRow back = parse_csv_line(line);
  EXPECT_FALSE(back.feasible.has_value());
  EXPECT_FALSE(back.length.has_value());
  EXPECT_TRUE(back.same_result(r));
}

// The outage columns: the campaign's limits and the path's outage totals.
TEST(CampaignRow, OutageColumnsRoundTrip) {
  CampaignRow r = row(4, "outage", 3708.25);
  r.outage_max_limit_s = 5.0;
  r.outage_max_s = 5.0;
  r.outage_total_s = 14.5;
  const std::string line = to_csv_line(r);
  EXPECT_EQ(line, "4,1004,10,uniform,outage,planned,1,3708.25,,,3,2,5,,5,14.5,0.25");
  const CampaignRow back = parse_csv_line(line);
  EXPECT_TRUE(back.same_result(r));
  EXPECT_EQ(back.outage_max_limit_s, 5.0);
  EXPECT_FALSE(back.outage_total_limit_s.has_value());
  EXPECT_EQ(back.outage_total_s, 14.5);
  CampaignRow other = back;
  other.outage_total_s = 14.0;
  EXPECT_FALSE(other.same_result(r));
  // A line of a results file written before these columns: read, without outage fields.
  const CampaignRow old = parse_csv_line("2,1002,10,uniform,paper,planned,1,5,,,3,2,0.25");
  EXPECT_EQ(old.length, 5.0);
  EXPECT_EQ(old.time_s, 0.25);
  EXPECT_FALSE(old.outage_max_limit_s.has_value());
}

// Under outage limits the outage methods are measured against the exact outage optimum, the
// others against the coverage-only optimum.
TEST(CampaignRow, OutageRowsGapToTheExactOutageLength) {
  std::vector<CampaignRow> rows = {row(0, "global", 4000.0), row(0, "outage", 3600.0), row(0, "outage-dp", 3780.0),
                                   row(0, "paper", 4100.0)};
  for (CampaignRow& r : rows) r.outage_max_limit_s = 5.0;
  fill_gaps(rows);
  EXPECT_DOUBLE_EQ(*rows[0].gap, 0.0);
  EXPECT_DOUBLE_EQ(*rows[1].gap, 0.0);
  EXPECT_DOUBLE_EQ(*rows[2].gap, 180.0 / 3600.0);
  EXPECT_DOUBLE_EQ(*rows[3].gap, 100.0 / 4000.0);
  // Without limits the outage method plans with zero tolerance: the coverage reference.
  for (CampaignRow& r : rows) r.outage_max_limit_s.reset();
  fill_gaps(rows);
  EXPECT_DOUBLE_EQ(*rows[1].gap, -400.0 / 4000.0);
}

TEST(CampaignRow, MalformedLinesAreRejected) {
  EXPECT_THROW((void)parse_csv_line("1,2,3"), std::invalid_argument);
  EXPECT_THROW((void)parse_csv_line("x,1002,10,uniform,paper,planned,1,5,,,3,2,0.25"), std::invalid_argument);
  EXPECT_THROW((void)parse_csv_line("2,1002,10,uniform,paper,planned,yes,5,,,3,2,0.25"), std::invalid_argument);
  EXPECT_THROW((void)parse_csv_line("2,1002,10,uniform,paper,planned,1,5m,,,3,2,0.25"), std::invalid_argument);
}

TEST(CampaignCsv, ReadsCommentsRowsAndDropsAnUnfinishedLastLine) {
  const auto path = std::filesystem::temp_directory_path() / ("cellfly_rows_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << "# cellfly campaign results\n# seed: 3\n"
        << campaign_csv_columns() << '\n'
        << to_csv_line(row(0, "paper", 10.0)) << '\n'
        << to_csv_line(row(1, "paper", std::nullopt)) << '\n'
        << "2,1002,10,unif";
  }
  const CampaignCsv csv = read_campaign_csv(path.string());
  EXPECT_EQ(csv.comments, (std::vector<std::string>{"cellfly campaign results", "seed: 3"}));
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_TRUE(csv.truncated_tail);
  EXPECT_EQ(csv.rows[0].length, 10.0);
  {
    std::ofstream out(path);
    out << "a,b,c\n";
  }
  EXPECT_THROW((void)read_campaign_csv(path.string()), std::runtime_error);
  std::filesystem::remove(path);
}

TEST(CampaignRows, SortedByInstanceThenMethodOrder) {
  std::vector<CampaignRow> rows{row(1, "paper", 1.0), row(0, "zeta", 1.0), row(0, "global", 1.0), row(0, "paper", 1.0)};
  sort_rows(rows, {"paper", "global"});
  EXPECT_EQ(rows[0].method, "paper");
  EXPECT_EQ(rows[1].method, "global");
  EXPECT_EQ(rows[2].method, "zeta");
  EXPECT_EQ(rows[3].instance, 1u);
}

// Instance 0: best global-optimum length is min(global 100, visibility 100.5) = 100, so the
// gaps are paper 0.01, visibility 0.005, global 0. Instance 1 has no global method; instance
// 2's global run failed: no gap for either.
TEST(CampaignRows, GapsAgainstTheBestGlobalOptimum) {
  std::vector<CampaignRow> rows{row(0, "paper", 101.0),         row(0, "global", 100.0), row(0, "visibility", 100.5),
                                row(1, "paper", 50.0),          row(2, "paper", 70.0),   row(2, "global", std::nullopt),
                                row(0, "method1", std::nullopt)};
  rows[5].feasible.reset();
  fill_gaps(rows);
  EXPECT_NEAR(*rows[0].gap, 0.01, 1e-15);
  EXPECT_EQ(*rows[1].gap, 0.0);
  EXPECT_NEAR(*rows[2].gap, 0.005, 1e-15);
  EXPECT_FALSE(rows[3].gap.has_value());
  EXPECT_FALSE(rows[4].gap.has_value());
  EXPECT_FALSE(rows[5].gap.has_value());
  EXPECT_FALSE(rows[6].gap.has_value());  // infeasible answer: no gap
}

}  // namespace
}  // namespace cellfly::verify
