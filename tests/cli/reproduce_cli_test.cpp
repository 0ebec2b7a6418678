#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"
#include "support/xml_check.hpp"

namespace {

using cellfly::test::read_file;
using cellfly::test::run_cellfly;
using cellfly::test::source_path;
using cellfly::test::TempDir;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string field;
  while (std::getline(s, field, sep)) out.push_back(field);
  return out;
}

// One quick run shared by the tests below (it plans a few dozen instances).
class ReproduceCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    result_ = new cellfly::test::CommandResult(run_cellfly("reproduce --quick --out '" + dir_->path().string() + "'"));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete dir_;
  }
  static TempDir* dir_;
  static cellfly::test::CommandResult* result_;
};
TempDir* ReproduceCommand::dir_ = nullptr;
cellfly::test::CommandResult* ReproduceCommand::result_ = nullptr;

TEST_F(ReproduceCommand, WritesEveryFigureAsWellFormedSvg) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  for (const char* name : {"fig07_08_sequences.svg", "fig09_method2_paths.svg", "fig10_length_vs_q.svg",
                           "fig11_iterations.svg", "fig12_all_methods.svg", "fig13_tradeoff.svg", "gap_ecdf.svg",
                           "runtime_vs_l.svg", "outage_time_vs_tmax.svg", "outage_time_vs_tmax_disconnected.svg"}) {
    const std::string svg = read_file(dir_->path() / name);
    ASSERT_FALSE(svg.empty()) << name;
    const auto check = cellfly::testing::check_xml(svg);
    EXPECT_TRUE(check.problem.empty()) << name << ": " << check.problem;
    EXPECT_EQ(check.count.count("svg"), 1U) << name;
  }
  EXPECT_FALSE(read_file(dir_->path() / "summary.md").empty());
}

TEST_F(ReproduceCommand, TableHasOneRowPerMethodWithTimeAtThirtyMetresPerSecond) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  std::stringstream csv(read_file(dir_->path() / "table3_completion_times.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "method,feasible,length_m,time_s,sequence,runtime_s");
  std::vector<std::string> methods;
  while (std::getline(csv, line)) {
    const auto f = split(line, ',');
    ASSERT_EQ(f.size(), 6U) << line;
    methods.push_back(f[0]);
    EXPECT_EQ(f[1], "1") << line;
    const double length = std::stod(f[2]);
    EXPECT_GT(length, 0.0);
    EXPECT_NEAR(std::stod(f[3]), length / 30.0, 1e-9) << line;
  }
  for (const char* m : {"paper", "method1", "method2 (Q = 8)", "visibility"}) {
    EXPECT_EQ(std::count(methods.begin(), methods.end(), m), 1) << m;
  }
  // The bundled map's uav.speed, written as given (docs/results.md quotes this header).
  EXPECT_NE(read_file(dir_->path() / "summary.md").find("| time at 30 m/s (s) |"), std::string::npos);
}

TEST_F(ReproduceCommand, MethodTwoLengthsDoNotGrowWithQ) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  std::stringstream csv(read_file(dir_->path() / "fig10_length_vs_q.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "q,length_m");
  std::vector<double> lengths;
  std::vector<int> qs;
  while (std::getline(csv, line)) {
    const auto f = split(line, ',');
    ASSERT_EQ(f.size(), 2U) << line;
    qs.push_back(std::stoi(f[0]));
    lengths.push_back(std::stod(f[1]));
  }
  ASSERT_EQ(qs, (std::vector<int>{2, 4, 8, 16, 32}));
  for (std::size_t k = 1; k < lengths.size(); ++k) EXPECT_LE(lengths[k], lengths[k - 1]) << "Q = " << qs[k];
}

// One row of outage_time_vs_tmax.csv.
struct OutageRow {
  std::string map;
  double t_max = 0.0;
  std::string method;
  bool feasible = false;
  double length = 0.0;
};

std::vector<OutageRow> outage_rows(const std::filesystem::path& file) {
  std::stringstream csv(read_file(file));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "map,t_max_s,method,grid_m,feasible,length_m,time_s,runtime_s");
  std::vector<OutageRow> rows;
  while (std::getline(csv, line)) {
    const auto f = split(line, ',');
    EXPECT_EQ(f.size(), 8U) << line;
    if (f.size() != 8U) continue;
    OutageRow r{f[0], std::stod(f[1]), f[2], f[4] == "1", f[4] == "1" ? std::stod(f[5]) : 0.0};
    rows.push_back(r);
  }
  return rows;
}

// The least over chains of stations from one covering the start to one covering the goal of
// the largest gap max(0, |ci - cj| - ri - rj) along the chain (minimax, Floyd-Warshall).
double bottleneck_gap(const nlohmann::json& sc) {
  const auto& st = sc["stations"];
  const std::size_t n = st.size();
  const double r = sc["radius"].get<double>();
  auto pos = [&](std::size_t i) { return std::pair{st[i]["x"].get<double>(), st[i]["y"].get<double>()}; };
  std::vector<std::vector<double>> g(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const auto [xi, yi] = pos(i);
      const auto [xj, yj] = pos(j);
      g[i][j] = std::max(0.0, std::hypot(xi - xj, yi - yj) - 2.0 * r);
    }
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) g[i][j] = std::min(g[i][j], std::max(g[i][k], g[k][j]));
  auto covers = [&](std::size_t i, const nlohmann::json& p) {
    const auto [x, y] = pos(i);
    return std::hypot(p[0].get<double>() - x, p[1].get<double>() - y) <= r;
  };
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (covers(i, sc["start"]) && covers(j, sc["goal"])) best = std::min(best, g[i][j]);
  return best;
}

double straight_length(const nlohmann::json& sc) {
  return std::hypot(sc["goal"][0].get<double>() - sc["start"][0].get<double>(),
                    sc["goal"][1].get<double>() - sc["start"][1].get<double>());
}

// Mission time against T_max: the exact curve never rises, starts at today's answer and ends at
// the straight line; on the disconnected map nothing is feasible below the narrowest gap (found
// here from the stations) and the exact method is feasible above it; the DP is feasible only
// where the exact method is, and never shorter.
TEST_F(ReproduceCommand, OutageCurvesFromTodaysAnswerToTheStraightLine) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const std::vector<OutageRow> rows = outage_rows(dir_->path() / "outage_time_vs_tmax.csv");
  const nlohmann::json def = nlohmann::json::parse(read_file(source_path("examples/scenarios/default.json")));
  const nlohmann::json dis = nlohmann::json::parse(read_file(source_path("examples/scenarios/disconnected.json")));
  const auto today = run_cellfly("plan '" + source_path("examples/scenarios/default.json") + "' --json -");
  ASSERT_EQ(today.exit_code, 0) << today.err;
  const double today_length = nlohmann::json::parse(today.out)["length"].get<double>();
  const double gap = bottleneck_gap(dis);
  const double speed = 30.0;  // neither file sets uav.speed
  ASSERT_GT(gap, 200.0);

  for (const std::string map : {"default", "disconnected"}) {
    const nlohmann::json& sc = map == "default" ? def : dis;
    std::vector<OutageRow> exact;
    std::vector<OutageRow> dp;
    for (const OutageRow& r : rows) {
      if (r.map != map) continue;
      (r.method == "outage" ? exact : dp).push_back(r);
    }
    ASSERT_GE(exact.size(), 5U) << map;
    ASSERT_EQ(dp.size(), exact.size()) << map;
    double previous = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < exact.size(); ++k) {
      EXPECT_EQ(dp[k].t_max, exact[k].t_max);
      if (k > 0) EXPECT_GT(exact[k].t_max, exact[k - 1].t_max);
      if (exact[k].feasible) {
        EXPECT_LE(exact[k].length, previous * (1.0 + 1e-9)) << map << " at T_max " << exact[k].t_max;
        previous = exact[k].length;
      }
      if (dp[k].feasible) {
        EXPECT_TRUE(exact[k].feasible) << map << " at T_max " << exact[k].t_max;
        EXPECT_GE(dp[k].length, exact[k].length * (1.0 - 1e-9)) << map << " at T_max " << exact[k].t_max;
      }
      if (map == "disconnected") {
        const bool above = exact[k].t_max * speed > gap;
        EXPECT_EQ(exact[k].feasible, above) << "T_max " << exact[k].t_max << ", gap " << gap / speed << " s";
      }
    }
    EXPECT_EQ(exact.front().t_max, 0.0);
    EXPECT_NEAR(exact.back().t_max, straight_length(sc) / speed, 1e-6);
    ASSERT_TRUE(exact.back().feasible) << map;
    EXPECT_NEAR(exact.back().length, straight_length(sc), 1e-9 * straight_length(sc)) << map;
    if (map == "default") {
      ASSERT_TRUE(exact.front().feasible);
      EXPECT_NEAR(exact.front().length, today_length, 1e-9 * today_length);
    } else {
      EXPECT_FALSE(exact.front().feasible);
      EXPECT_FALSE(dp.front().feasible);
    }
  }
  // The thresholds file: 0 on the connected map, the narrowest gap's duration on the other.
  std::stringstream thresholds(read_file(dir_->path() / "outage_thresholds.csv"));
  std::string line;
  std::getline(thresholds, line);
  EXPECT_EQ(line, "map,threshold_s,straight_s");
  std::getline(thresholds, line);
  EXPECT_EQ(split(line, ',')[0], "default");
  EXPECT_EQ(std::stod(split(line, ',')[1]), 0.0);
  std::getline(thresholds, line);
  EXPECT_EQ(split(line, ',')[0], "disconnected");
  EXPECT_NEAR(std::stod(split(line, ',')[1]), gap / speed, 1e-8);
}

// `--scenario FILE`: the single-map figures are titled with that scenario's name, Table 3 times
// the paths at its cruise speed, and the output folder, new here, is reported once.
class ReproduceOwnScenario : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    nlohmann::json sc = nlohmann::json::parse(read_file(source_path("examples/scenarios/default.json")));
    sc["name"] = "slow-map";
    sc["uav"]["speed"] = 20.0;
    const auto file = dir_->write("slow.json", sc.dump());
    result_ = new cellfly::test::CommandResult(
        run_cellfly("reproduce --quick --scenario '" + file.string() + "' --out '" + out().string() + "'"));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete dir_;
  }
  static std::filesystem::path out() { return dir_->path() / "figures"; }
  static TempDir* dir_;
  static cellfly::test::CommandResult* result_;
};
TempDir* ReproduceOwnScenario::dir_ = nullptr;
cellfly::test::CommandResult* ReproduceOwnScenario::result_ = nullptr;

TEST_F(ReproduceOwnScenario, TitlesNameTheScenario) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  for (const char* name : {"fig07_08_sequences.svg", "fig09_method2_paths.svg", "fig10_length_vs_q.svg",
                           "fig12_all_methods.svg", "fig13_tradeoff.svg"}) {
    const std::string svg = read_file(out() / name);
    EXPECT_NE(svg.find("scenario slow-map"), std::string::npos) << name;
    EXPECT_EQ(svg.find("default map"), std::string::npos) << name;
  }
}

TEST_F(ReproduceOwnScenario, TableTimesAtTheScenarioSpeed) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  std::stringstream csv(read_file(out() / "table3_completion_times.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  int rows = 0;
  while (std::getline(csv, line)) {
    const auto f = split(line, ',');
    ASSERT_EQ(f.size(), 6U) << line;
    EXPECT_NEAR(std::stod(f[3]), std::stod(f[2]) / 20.0, 1e-9) << line;
    ++rows;
  }
  EXPECT_GE(rows, 4);
  EXPECT_NE(read_file(out() / "summary.md").find("| time at 20 m/s (s) |"), std::string::npos);
}

TEST_F(ReproduceOwnScenario, ReportsTheNewOutputFolderOnce) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  EXPECT_EQ(result_->err, "cellfly: created folder " + out().string() + "\n");
}

}  // namespace
