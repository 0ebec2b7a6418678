#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  for (const char* name :
       {"fig07_08_sequences.svg", "fig09_method2_paths.svg", "fig10_length_vs_q.svg", "fig11_iterations.svg",
        "fig12_all_methods.svg", "fig13_tradeoff.svg", "gap_ecdf.svg", "runtime_vs_l.svg"}) {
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
