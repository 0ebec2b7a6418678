#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/scenario_error_cases.hpp"

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A fresh folder per test (ctest runs tests in parallel).
fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name) c = (c == '/') ? '_' : c;
  const fs::path dir = fs::temp_directory_path() / ("cellfly_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

CommandRun run_cellfly(const fs::path& dir, const std::string& args) {
  const fs::path out = dir / "stdout.txt";
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = shell_quote(CELLFLY_EXE) + " " + args + " >" + shell_quote(out.string()) + " 2>" +
                          shell_quote(err.string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  CommandRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// Everything left in dir besides the scenario file itself.
std::string leftovers(const fs::path& dir, const fs::path& keep) {
  std::string names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path() != keep && !e.is_directory()) names += e.path().filename().string() + " ";
  }
  return names;
}

std::string plan_args(const fs::path& scenario, const fs::path& dir) {
  return "plan " + shell_quote(scenario.string()) + " --json " + shell_quote((dir / "out" / "plan.json").string()) +
         " --svg " + shell_quote((dir / "out" / "plan.svg").string());
}

const char* kValid = R"({"stations": [[0, 0], [800, 0]], "radius": 500, "start": [0, 0], "goal": [800, 0]})";

// The control: a valid scenario exits 0 and writes both files.
TEST(CliBadInput, ValidScenarioWritesBothFiles) {
  const fs::path dir = test_dir();
  const fs::path file = dir / "ok.json";
  std::ofstream(file) << kValid;
  const CommandRun r = run_cellfly(dir, plan_args(file, dir));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "plan.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "plan.svg"));
  fs::remove_all(dir);
}

// An output folder that does not exist is created, and the run says so once on stderr; into a
// folder that exists it says nothing.
TEST(CliOutputFolder, CreatingTheFolderIsReportedOnce) {
  const fs::path dir = test_dir();
  const fs::path file = dir / "ok.json";
  std::ofstream(file) << kValid;
  const CommandRun first = run_cellfly(dir, plan_args(file, dir));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.err, "cellfly: created folder " + (dir / "out").string() + "\n");
  EXPECT_TRUE(fs::is_directory(dir / "out"));
  const CommandRun again = run_cellfly(dir, plan_args(file, dir));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.err, "");
  fs::remove_all(dir);
}

class CliScenarioErrors : public ::testing::TestWithParam<cellfly::testing::ScenarioErrorCase> {};

TEST_P(CliScenarioErrors, ExitTwoOneLineNoOutput) {
  const auto& c = GetParam();
  const fs::path dir = test_dir();
  const fs::path file = dir / "scenario.json";
  std::ofstream(file, std::ios::binary) << c.text;
  const CommandRun r = run_cellfly(dir, plan_args(file, dir));
  EXPECT_EQ(r.exit_code, 2);
  const std::string expected = "cellfly: error: " + file.string() + ": " + c.message;
  if (c.prefix) {
    EXPECT_EQ(r.err.substr(0, expected.size()), expected) << r.err;
  } else {
    EXPECT_EQ(r.err, expected + "\n");
  }
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "exactly one line on stderr: " << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(leftovers(dir, file), "") << "a failing run must leave no output behind";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Loader, CliScenarioErrors, ::testing::ValuesIn(cellfly::testing::scenario_error_cases()),
                         [](const auto& info) { return info.param.label; });

TEST(CliBadInput, MissingFile) {
  const fs::path dir = test_dir();
  const fs::path file = dir / "absent.json";
  const CommandRun r = run_cellfly(dir, plan_args(file, dir));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "cellfly: error: " + file.string() + ": no such file\n");
  EXPECT_EQ(leftovers(dir, file), "");
  fs::remove_all(dir);
}

TEST(CliBadInput, Directory) {
  const fs::path dir = test_dir();
  const fs::path sub = dir / "scenarios";
  fs::create_directories(sub);
  const CommandRun r = run_cellfly(dir, plan_args(sub, dir));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "cellfly: error: " + sub.string() + ": is a directory, not a scenario file\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// An output path under a regular file can be neither created nor written, even by root.
TEST(CliBadInput, UnwritableOutputIsBadInput) {
  const fs::path dir = test_dir();
  const fs::path file = dir / "ok.json";
  std::ofstream(file) << kValid;
  for (const std::string option : {"--json", "--svg"}) {
    const fs::path out = file / "plan.out";
    const CommandRun r = run_cellfly(dir, "plan " + file.string() + " " + option + " " + out.string());
    EXPECT_EQ(r.exit_code, 2) << option;
    EXPECT_EQ(r.err, "cellfly: error: " + out.string() + ": cannot be written\n") << option;
  }
  fs::remove_all(dir);
}

TEST(CliBadInput, UnknownMethod) {
  const fs::path dir = test_dir();
  const fs::path file = dir / "ok.json";
  std::ofstream(file) << kValid;
  const CommandRun r = run_cellfly(dir, plan_args(file, dir) + " --method nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("cellfly: error: unknown method \"nope\" (known: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(CliBadInput, BadOptionValueIsAUsageError) {
  const fs::path dir = test_dir();
  const fs::path file = dir / "ok.json";
  std::ofstream(file) << kValid;
  EXPECT_EQ(run_cellfly(dir, plan_args(file, dir) + " --tolerance -1").exit_code, 2);
  EXPECT_EQ(run_cellfly(dir, plan_args(file, dir) + " --max-sequences 0").exit_code, 2);
  EXPECT_EQ(run_cellfly(dir, "plan").exit_code, 2);
  EXPECT_EQ(run_cellfly(dir, "").exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// Limits: a chain g0 - g1 - g2 with a chord g0 - g2 has two candidate sequences (g0 g2 and
// g0 g1 g2); exhaustive enumeration capped at one sequence must stop with exit 3.
TEST(CliLimits, SequenceCapExitsThree) {
  const fs::path dir = test_dir();
  const fs::path file = dir / "triangle.json";
  std::ofstream(file) << R"({"stations": [[0, 0], [500, 600], [1000, 0]], "radius": 600,
                             "start": [-500, 0], "goal": [1500, 0]})";
  const CommandRun r = run_cellfly(dir, plan_args(file, dir) + " --no-bound --max-sequences 1");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err.rfind("cellfly: error: paper: more than 1 candidate sequences; raise --max-sequences", 0), 0u)
      << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir / "out"));
  // The same scenario within the cap plans.
  EXPECT_EQ(run_cellfly(dir, plan_args(file, dir) + " --no-bound --max-sequences 2").exit_code, 0);
  fs::remove_all(dir);
}

// method2's two limits, checked before the quantised graph is allocated: the points (lenses x Q
// above 20,000,000) and the edges (sum over disks of the square of the points in each, above
// 400,000,000). The triangle has 3 lenses.
TEST(CliLimits, MethodTwoPointAndEdgeLimitsExitThree) {
  const fs::path dir = test_dir();
  const fs::path file = dir / "triangle.json";
  std::ofstream(file) << R"({"stations": [[0, 0], [500, 600], [1000, 0]], "radius": 600,
                             "start": [-500, 0], "goal": [1500, 0]})";
  const CommandRun points = run_cellfly(dir, plan_args(file, dir) + " --method method2 --q 10000000");
  EXPECT_EQ(points.exit_code, 3);
  EXPECT_EQ(points.err,
            "cellfly: error: method2: 3 lenses x Q = 10000000 points exceed the limit of 20000000; lower --q\n");
  EXPECT_EQ(points.out, "");
  const CommandRun edges = run_cellfly(dir, plan_args(file, dir) + " --method method2 --q 20000");
  EXPECT_EQ(edges.exit_code, 3);
  EXPECT_EQ(edges.err.rfind("cellfly: error: method2: the graph would have ", 0), 0u) << edges.err;
  EXPECT_NE(edges.err.find(" edges (L = 3, Q = 20000), more than the limit of 400000000; lower --q\n"),
            std::string::npos)
      << edges.err;
  EXPECT_EQ(edges.err.find('\n'), edges.err.size() - 1) << edges.err;
  EXPECT_EQ(edges.out, "");
  EXPECT_FALSE(fs::exists(dir / "out"));
  // The same scenario at the default Q plans.
  EXPECT_EQ(run_cellfly(dir, plan_args(file, dir) + " --method method2").exit_code, 0);
  fs::remove_all(dir);
}

}  // namespace
