#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "cellfly/core/scenario_error.hpp"
#include "cellfly/verify/campaign/campaign_runner.hpp"

namespace cellfly::verify {
namespace {

namespace fs = std::filesystem;

class CampaignRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("cellfly_campaign_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    config_.instances = 4;
    config_.stations = {6, 12};
    config_.seed = 11;
    // "global" stands in for a global-optimum method so that the gap column is exercised:
    // it returns the paper method's answer, so the paper's gap must be exactly 0.
    config_.methods = {"paper", "global"};
    runners_ = MethodRunners::standard(config_.method_options);
    runners_.add("global", runners_.at("paper"));
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path dir(const std::string& name) const { return root_ / name; }

  CampaignOutcome run(const std::string& name, unsigned threads = 1, Shard shard = {}, bool resume = false,
                      const std::atomic<bool>* stop = nullptr,
                      std::function<void(const ProgressSnapshot&)> progress = {}) {
    CampaignRunOptions o;
    o.threads = threads;
    o.shard = shard;
    o.resume = resume;
    o.stop = stop;
    o.on_progress = std::move(progress);
    return run_campaign(config_, dir(name), runners_, o);
  }

  fs::path root_;
  CampaignConfig config_;
  MethodRunners runners_;
};

/// The data lines of results.csv without the time column: what must not depend on threads,
/// shards, order or interruptions.
std::vector<std::string> rows_without_time(const fs::path& folder) {
  std::ifstream in(folder / "results.csv");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    lines.push_back(line.substr(0, line.rfind(',')));
  }
  return lines;
}

TEST_F(CampaignRunner, WritesSortedRowsWithGapsAndASummary) {
  const CampaignOutcome out = run("a");
  EXPECT_TRUE(out.complete);
  EXPECT_FALSE(out.interrupted);
  EXPECT_EQ(out.pairs_total, 16u);
  EXPECT_EQ(out.pairs_done, 16u);
  const CampaignCsv csv = read_campaign_csv((dir("a") / "results.csv").string());
  ASSERT_EQ(csv.rows.size(), 16u);
  std::size_t feasible = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const CampaignRow& r = csv.rows[i];
    EXPECT_EQ(r.instance, i / 2);
    EXPECT_EQ(r.method, i % 2 == 0 ? "paper" : "global");
    EXPECT_EQ(r.stations, i / 2 < 4 ? 6u : 12u);
    EXPECT_EQ(r.seed, campaign_instance(config_, r.instance).seed);
    ASSERT_TRUE(r.feasible.has_value());
    EXPECT_EQ(r.feasible == true, r.length.has_value());
    if (*r.feasible) {
      ++feasible;
      ASSERT_TRUE(r.gap.has_value());
      EXPECT_EQ(*r.gap, 0.0);
    }
  }
  EXPECT_GT(feasible, 0u);  // the campaign exercises the planner, not only infeasible instances
  bool seed_line = false;
  for (const std::string& c : csv.comments) seed_line = seed_line || c == "seed: 11";
  EXPECT_TRUE(seed_line);
  std::ifstream s(dir("a") / "summary.json");
  const auto summary = nlohmann::json::parse(s);
  EXPECT_EQ(summary["rows"], 16);
  EXPECT_EQ(summary["complete"], true);
  EXPECT_EQ(summary["methods"]["paper"]["rows"], 8);
  EXPECT_EQ(summary["methods"]["paper"]["gap"]["max"], 0.0);
}

TEST_F(CampaignRunner, SameSeedSameRowsAnotherSeedOtherRows) {
  run("a");
  run("b");
  EXPECT_EQ(rows_without_time(dir("a")), rows_without_time(dir("b")));
  config_.seed = 12;
  run("c");
  EXPECT_NE(rows_without_time(dir("a")), rows_without_time(dir("c")));
}

TEST_F(CampaignRunner, ThreadCountDoesNotChangeTheRows) {
  run("one", 1);
  run("two", 2);
  run("three", 3);
  EXPECT_EQ(rows_without_time(dir("one")), rows_without_time(dir("two")));
  EXPECT_EQ(rows_without_time(dir("one")), rows_without_time(dir("three")));
}

TEST_F(CampaignRunner, ShardsMergeIntoTheUnshardedResult) {
  run("all");
  const CampaignOutcome s0 = run("s0", 1, {0, 2});
  const CampaignOutcome s1 = run("s1", 2, {1, 2});
  EXPECT_EQ(s0.pairs_total, 8u);  // instances 0, 2, 4, 6
  EXPECT_EQ(s1.pairs_total, 8u);
  for (const CampaignRow& r : read_campaign_csv((dir("s1") / "results.csv").string()).rows)
    EXPECT_EQ(r.instance % 2, 1u);
  std::vector<std::string> warnings;
  const CampaignOutcome m =
      merge_campaigns({dir("s1"), dir("s0")}, dir("merged"), [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_TRUE(m.complete);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(rows_without_time(dir("merged")), rows_without_time(dir("all")));
  EXPECT_EQ(read_stored_campaign(dir("merged")).shard, (Shard{0, 1}));
}

TEST_F(CampaignRunner, MergeRefusesMismatchedShards) {
  run("s0", 1, {0, 2});
  EXPECT_THROW(merge_campaigns({dir("s0"), dir("s0")}, dir("m1")), std::invalid_argument);
  config_.seed = 99;
  run("other", 1, {1, 2});
  EXPECT_THROW(merge_campaigns({dir("s0"), dir("other")}, dir("m2")), std::invalid_argument);
  // A missing shard: merged, but incomplete and reported.
  std::vector<std::string> warnings;
  const CampaignOutcome m =
      merge_campaigns({dir("s0")}, dir("m3"), [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_FALSE(m.complete);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("1/2"), std::string::npos);
}

TEST_F(CampaignRunner, StopKeepsCompletedRowsAndResumeFinishesIdentically) {
  run("full");
  std::atomic<bool> stop{false};
  const CampaignOutcome partial = run("part", 1, {}, false, &stop, [&](const ProgressSnapshot& p) {
    if (p.done >= 5) stop = true;
  });
  EXPECT_TRUE(partial.interrupted);
  EXPECT_FALSE(partial.complete);
  EXPECT_GE(partial.pairs_done, 5u);
  EXPECT_LT(partial.pairs_done, 16u);
  EXPECT_EQ(read_campaign_csv((dir("part") / "results.csv").string()).rows.size(), partial.pairs_done);

  const CampaignOutcome resumed = run("part", 2, {}, true);
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.pairs_resumed, partial.pairs_done);
  EXPECT_EQ(rows_without_time(dir("part")), rows_without_time(dir("full")));
}

// A killed run leaves rows in completion order and maybe half a line: resume drops the half
// line, skips the complete pairs and ends with the same file.
TEST_F(CampaignRunner, ResumeAfterAKillMidLine) {
  run("full", 2);
  fs::create_directories(dir("killed"));
  fs::copy_file(dir("full") / "campaign.json", dir("killed") / "campaign.json");
  {
    std::ifstream in(dir("full") / "results.csv");
    std::ofstream out(dir("killed") / "results.csv");
    std::string line;
    int data = 0;
    std::vector<std::string> kept;
    while (std::getline(in, line)) {
      if (line[0] == '#' || line.rfind("instance,", 0) == 0) {
        out << line << '\n';
      } else if (data++ < 7) {
        kept.push_back(line);
      }
    }
    for (auto it = kept.rbegin(); it != kept.rend(); ++it) out << *it << '\n';  // out of order
    out << "7,123,12,uni";
  }
  const CampaignOutcome resumed = run("killed", 1, {}, true);
  EXPECT_EQ(resumed.pairs_resumed, 7u);
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(rows_without_time(dir("killed")), rows_without_time(dir("full")));
}

TEST_F(CampaignRunner, ResumeOnACompleteCampaignRunsNothing) {
  run("a");
  std::size_t calls = 0;
  const CampaignOutcome again = run("a", 1, {}, true, nullptr, [&](const ProgressSnapshot&) { ++calls; });
  EXPECT_EQ(calls, 0u);
  EXPECT_EQ(again.pairs_resumed, 16u);
  EXPECT_TRUE(again.complete);
}

TEST_F(CampaignRunner, RefusesToOverwriteOrToResumeAnotherCampaign) {
  run("a");
  EXPECT_THROW(run("a"), std::invalid_argument);
  config_.instances = 5;
  EXPECT_THROW(run("a", 1, {}, true), std::invalid_argument);
  config_.instances = 4;
  EXPECT_THROW(run("a", 1, {1, 2}, true), std::invalid_argument);
}

TEST_F(CampaignRunner, UnknownMethodIsAnErrorBeforeAnyWork) {
  config_.methods = {"paper", "simplex"};
  try {
    run("u");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"simplex\""), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("paper"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir("u")));
}

TEST_F(CampaignRunner, MethodFailuresBecomeRowsNotErrors) {
  runners_.add("global", [](const core::Scenario& sc) -> MethodRun {
    if (sc.stations.size() > 6) throw core::LimitError("too many stations for this test");
    throw std::runtime_error("boom");
  });
  std::vector<std::string> warnings;
  CampaignRunOptions o;
  o.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  const CampaignOutcome out = run_campaign(config_, dir("f"), runners_, o);
  EXPECT_TRUE(out.complete);
  EXPECT_EQ(out.failures, 8u);
  EXPECT_EQ(warnings.size(), 8u);
  for (const CampaignRow& r : read_campaign_csv((dir("f") / "results.csv").string()).rows) {
    if (r.method != "global") continue;
    EXPECT_EQ(r.status, r.stations > 6 ? "limit" : "error");
    EXPECT_FALSE(r.feasible.has_value());
    EXPECT_FALSE(r.gap.has_value());
  }
}

TEST_F(CampaignRunner, CertifiedGapIsRecorded) {
  const MethodRunner paper = runners_.at("paper");
  runners_.add("global", [paper](const core::Scenario& sc) {
    MethodRun run = paper(sc);
    run.certified_gap = 1e-9;
    return run;
  });
  run("c");
  for (const CampaignRow& r : read_campaign_csv((dir("c") / "results.csv").string()).rows) {
    EXPECT_EQ(r.certified_gap.has_value(), r.method == "global");
  }
}

}  // namespace
}  // namespace cellfly::verify
