#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "support/run_command.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using cellfly::testing::quoted;
using cellfly::testing::run_command;

const std::string kExe = CELLFLY_EXE;

class CampaignCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("cellfly_cli_campaign_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string out(const std::string& name) const { return quoted((root_ / name).string()); }

  /// A tiny campaign: 3 instances at L = 6 and at L = 10, seed 7.
  cellfly::testing::CommandResult campaign(const std::string& extra) const {
    return run_command(kExe + " campaign --instances 3 --stations 6,10 --seed 7 --no-progress " + extra);
  }

  fs::path root_;
};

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

TEST_F(CampaignCommand, WritesTheFilesWithAHeader) {
  const auto r = campaign("--out " + out("a"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rows: 6 of 6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cellfly: created folder " + (root_ / "a").string() + "\n"), std::string::npos) << r.output;
  const auto rows = rows_without_time(root_ / "a");
  ASSERT_EQ(rows.size(), 7u);  // the column line and 6 rows
  EXPECT_EQ(rows[0],
            "instance,seed,L,layout,method,status,feasible,length,gap,certified_gap,iterations,sequences,"
            "outage_max_limit_s,outage_total_limit_s,outage_max_s,outage_total_s");
  std::ifstream in(root_ / "a" / "results.csv");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "# cellfly campaign results");
  EXPECT_TRUE(fs::exists(root_ / "a" / "summary.json"));
  EXPECT_TRUE(fs::exists(root_ / "a" / "campaign.json"));
}

TEST_F(CampaignCommand, ThreadsAndShardsGiveTheSameRows) {
  ASSERT_EQ(campaign("--out " + out("one")).exit_code, 0);
  ASSERT_EQ(campaign("--threads 2 --out " + out("two")).exit_code, 0);
  ASSERT_EQ(campaign("--shard 0/2 --out " + out("s0")).exit_code, 0);
  ASSERT_EQ(campaign("--shard 1/2 --threads 2 --out " + out("s1")).exit_code, 0);
  const auto m = run_command(kExe + " campaign merge " + out("s0") + " " + out("s1") + " --out " + out("merged"));
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_NE(m.output.find("6 of 6 rows"), std::string::npos) << m.output;
  const auto reference = rows_without_time(root_ / "one");
  EXPECT_EQ(rows_without_time(root_ / "two"), reference);
  EXPECT_EQ(rows_without_time(root_ / "merged"), reference);
  EXPECT_EQ(rows_without_time(root_ / "s0").size(), 1u + 3u);  // instances 0, 2, 4
}

// A merge that fails its checks leaves no output folder behind.
TEST_F(CampaignCommand, FailedMergeCreatesNoFolder) {
  ASSERT_EQ(campaign("--shard 0/2 --out " + out("s0")).exit_code, 0);
  const auto m = run_command(kExe + " campaign merge " + out("s0") + " " + out("s0") + " --out " + out("merged"));
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find("is given twice"), std::string::npos) << m.output;
  EXPECT_FALSE(fs::exists(root_ / "merged"));
  EXPECT_EQ(m.output.find("created folder"), std::string::npos) << m.output;
}

TEST_F(CampaignCommand, ResumeAfterAPartialRunGivesTheSameFile) {
  ASSERT_EQ(campaign("--out " + out("full")).exit_code, 0);
  fs::create_directories(root_ / "part");
  fs::copy_file(root_ / "full" / "campaign.json", root_ / "part" / "campaign.json");
  {
    std::ifstream in(root_ / "full" / "results.csv");
    std::ofstream part(root_ / "part" / "results.csv");
    std::string line;
    int data = 0;
    while (std::getline(in, line)) {
      const bool is_row = line[0] != '#' && line.rfind("instance,", 0) != 0;
      if (!is_row || data++ < 2) part << line << '\n';
    }
    part << "2,99";  // a row cut short by a kill
  }
  // The stored campaign is used: no other option is needed.
  const auto r = run_command(kExe + " campaign --resume --no-progress --out " + out("part"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resumed: 2 pairs"), std::string::npos) << r.output;
  EXPECT_EQ(rows_without_time(root_ / "part"), rows_without_time(root_ / "full"));
  // Changing the campaign on resume is refused.
  const auto changed = run_command(kExe + " campaign --resume --seed 8 --no-progress --out " + out("part"));
  EXPECT_EQ(changed.exit_code, 2) << changed.output;
  EXPECT_NE(changed.output.find("different campaign"), std::string::npos) << changed.output;
}

TEST_F(CampaignCommand, BadInputIsExitTwo) {
  const auto unknown = campaign("--methods paper,simplex --out " + out("u"));
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("unknown method \"simplex\""), std::string::npos) << unknown.output;
  EXPECT_FALSE(fs::exists(root_ / "u"));
  EXPECT_EQ(campaign("--shard 2/2 --out " + out("s")).exit_code, 2);
  EXPECT_EQ(campaign("").exit_code, 2);  // no --out
  ASSERT_EQ(campaign("--out " + out("a")).exit_code, 0);
  const auto again = campaign("--out " + out("a"));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
}

TEST_F(CampaignCommand, ConfigFileAndOptionsOverridingIt) {
  {
    std::ofstream cfg(root_ / "c.json");
    cfg << R"({"instances": 2, "stations": [5], "seed": 3, "layout": {"type": "hex", "radius": 450}})";
  }
  const auto r = run_command(kExe + " campaign --no-progress --config " + quoted((root_ / "c.json").string()) +
                             " --stations 7 --out " + out("c"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = rows_without_time(root_ / "c");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NE(rows[1].find(",7,hex,paper,"), std::string::npos) << rows[1];
  std::ifstream stored(root_ / "c" / "campaign.json");
  const auto doc = nlohmann::json::parse(stored);
  EXPECT_EQ(doc["seed"], 3);
  EXPECT_EQ(doc["layout"]["radius"], 450.0);
}

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  std::string field;
  while (std::getline(s, field, ',')) f.push_back(field);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

// Outage limits from the config file, and --max-outage overriding its maximum: every row
// records the limits; the outage methods' rows their outage totals, within the limits; the
// grid baseline is never shorter than the exact outage method and is measured against it.
TEST_F(CampaignCommand, OutageLimitsReachEveryRow) {
  {
    std::ofstream cfg(root_ / "o.json");
    cfg << R"({"instances": 2, "stations": [16], "seed": 5, "methods": ["global", "outage", "outage-dp"],
               "method_options": {"grid": 100}, "outage": {"max_duration_s": 2, "total_duration_s": 12}})";
  }
  const auto r = run_command(kExe + " campaign --no-progress --config " + quoted((root_ / "o.json").string()) +
                             " --max-outage 6 --out " + out("o"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(root_ / "o" / "results.csv");
  std::string line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#' && line.rfind("instance,", 0) != 0) rows.push_back(csv_fields(line));
  }
  ASSERT_EQ(rows.size(), 6u);
  int feasible_outage = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& f = rows[i];
    ASSERT_EQ(f.size(), 17u) << line;
    EXPECT_EQ(f[4], (std::vector<std::string>{"global", "outage", "outage-dp"})[i % 3]);
    EXPECT_EQ(f[12], "6") << "the flag overrides the config's maximum";
    EXPECT_EQ(f[13], "12");
    if (f[4] == "global") {
      EXPECT_TRUE(f[14].empty() && f[15].empty()) << "a coverage-only method reports no outage";
      continue;
    }
    if (f[6] != "1") continue;
    EXPECT_LE(std::stod(f[14]), 6.0 + 1e-9);
    EXPECT_LE(std::stod(f[15]), 12.0 + 1e-9);
    EXPECT_LE(std::stod(f[14]), std::stod(f[15]) + 1e-12);
    if (f[4] == "outage") {
      ++feasible_outage;
      EXPECT_EQ(f[8], "0") << "the exact outage row is its own reference";
      if (rows[i - 1][6] == "1") {
        EXPECT_LE(std::stod(f[7]), std::stod(rows[i - 1][7]) * (1.0 + 1e-9)) << "no longer than coverage only";
      }
    } else {
      ASSERT_EQ(rows[i - 1][6], "1") << "the DP finds a path only where the exact method does";
      EXPECT_GE(std::stod(f[7]), std::stod(rows[i - 1][7]) * (1.0 - 1e-9));
      EXPECT_GE(std::stod(f[8]), -1e-9);
    }
  }
  EXPECT_GE(feasible_outage, 1);
  std::ifstream stored(root_ / "o" / "campaign.json");
  const auto doc = nlohmann::json::parse(stored);
  EXPECT_EQ(doc["outage"]["max_duration_s"], 6.0);
  EXPECT_EQ(doc["outage"]["total_duration_s"], 12.0);
  const auto bad = campaign("--max-outage -3 --out " + out("b"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--max-outage must be a number of seconds >= 0"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(root_ / "b"));
}

// Ctrl-C: the run stops, keeps its rows (the first instances, in order, with one thread) and
// exits 130; those rows are the ones a complete run of that many instances writes.
TEST_F(CampaignCommand, InterruptKeepsCompletedRows) {
  const std::string dir = (root_ / "big").string();
  const std::string log = (root_ / "big.log").string();
  std::vector<std::string> argv_s{kExe,     "campaign", "--instances",   "1000000", "--stations", "8",
                                  "--seed", "7",        "--no-progress", "--out",   dir};
  std::vector<char*> argv;
  for (std::string& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, kExe.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && rows_without_time(dir).size() < 1 + 4) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);

  const auto kept = rows_without_time(dir);
  ASSERT_GE(kept.size(), 1u + 4u);
  const std::size_t k = kept.size() - 1;
  const auto r = run_command(kExe + " campaign --instances " + std::to_string(k) +
                             " --stations 8 --seed 7 --no-progress --out " + out("small"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(rows_without_time(root_ / "small"), kept);
}

}  // namespace
