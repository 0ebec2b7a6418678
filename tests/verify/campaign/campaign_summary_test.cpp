#include <gtest/gtest.h>

#include "cellfly/verify/campaign/campaign_summary.hpp"
#include "cellfly/verify/campaign/progress_meter.hpp"

namespace cellfly::verify {
namespace {

// numpy.quantile([1, 2, 3, 4], q): h = 3q; 0.5 -> 2.5, 0.95 -> h = 2.85 -> 3 + 0.85 = 3.85.
TEST(Quantile, LinearInterpolationBetweenRanks) {
  const std::vector<double> x{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.95), 3.85);
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile_sorted({7.0}, 0.95), 7.0);
  EXPECT_THROW((void)quantile_sorted({}, 0.5), std::invalid_argument);
}

TEST(Distribution, FiveNumbers) {
  const auto d = distribution({4, 1, 3, 2});
  EXPECT_EQ(d["count"], 4);
  EXPECT_EQ(d["min"], 1.0);
  EXPECT_EQ(d["median"], 2.5);
  EXPECT_NEAR(d["p95"].get<double>(), 3.85, 1e-12);
  EXPECT_EQ(d["max"], 4.0);
  EXPECT_TRUE(distribution({}).is_null());
}

TEST(Summarise, CountsAndDistributionsPerMethodAndL) {
  std::vector<CampaignRow> rows(5);
  const char* methods[] = {"paper", "paper", "paper", "global", "global"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].instance = i;
    rows[i].stations = i < 2 ? 5 : 10;
    rows[i].method = methods[i];
    rows[i].time_s = static_cast<double>(i + 1);
  }
  rows[0].feasible = true;
  rows[0].gap = 0.02;
  rows[1].feasible = false;
  rows[2].feasible = true;
  rows[2].gap = 0.0;
  rows[3].feasible = true;  // rows[4]: failed (no feasible value)
  const auto s = summarise(rows, {"paper", "global"});
  const auto& paper = s["methods"]["paper"];
  EXPECT_EQ(paper["rows"], 3);
  EXPECT_EQ(paper["feasible"], 2);
  EXPECT_EQ(paper["infeasible"], 1);
  EXPECT_EQ(paper["failed"], 0);
  EXPECT_EQ(paper["gap"]["max"], 0.02);
  EXPECT_EQ(paper["gap"]["median"], 0.01);
  EXPECT_EQ(paper["time_s"]["median"], 2.0);
  EXPECT_TRUE(paper["certified_gap"].is_null());
  EXPECT_EQ(s["methods"]["global"]["failed"], 1);
  EXPECT_EQ(s["methods"].begin().key(), "paper");  // the campaign's method order
  ASSERT_EQ(s["by_stations"].size(), 2u);
  EXPECT_EQ(s["by_stations"][0]["L"], 5);
  EXPECT_EQ(s["by_stations"][0]["methods"]["paper"]["rows"], 2);
  EXPECT_EQ(s["by_stations"][1]["methods"]["global"]["rows"], 2);
}

TEST(Progress, DurationsRateAndEta) {
  EXPECT_EQ(format_duration(12.2), "12s");
  EXPECT_EQ(format_duration(187.0), "3:07");
  EXPECT_EQ(format_duration(3909.0), "1:05:09");
  // 37 done in 14.8 s: 2.5/s; 83 left: 33.2 s.
  EXPECT_EQ(progress_text({37, 120, 0, 14.8}), "37/120 (30.8%)  2.50/s  elapsed 15s  ETA 33s");
  // 20 of the 37 were done before this run: 17 / 8.5 s = 2/s; 83 left: 41.5 s -> 42 s.
  EXPECT_EQ(progress_text({37, 120, 20, 8.5}), "37/120 (30.8%)  2.00/s  elapsed 9s  ETA 42s");
  EXPECT_EQ(progress_text({0, 10, 0, 0.0}), "0/10 (0.0%)  0.00/s  elapsed 0s  ETA ?");
  EXPECT_EQ(progress_bar({37, 120, 0, 14.8}, 10).substr(0, 13), "[###-------] ");
}

}  // namespace
}  // namespace cellfly::verify
