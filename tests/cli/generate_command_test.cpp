#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/query_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

namespace fs = std::filesystem;

TEST(GenerateCommand, WritesTheSeededNetworkAndItsQueries) {
  const TempDir dir;
  const fs::path file = dir.path() / "hex.json";
  const auto r =
      run_cellfly("generate --layout hex --stations 300 --isd 900 --seed 7 --queries 20 --out '" + file.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("300 stations, 20 crossing queries"), std::string::npos) << r.out;

  core::LayoutOptions o;
  o.layout = core::Layout::Hex;
  o.stations = 300;
  o.isd = 900.0;
  const core::Scenario expected = core::generate_instance(o, 7);
  const core::Scenario got = core::load_scenario(file);
  ASSERT_EQ(got.stations.size(), expected.stations.size());
  for (std::size_t i = 0; i < got.stations.size(); ++i) {
    EXPECT_EQ(got.stations[i].position, expected.stations[i].position) << i;  // doubles survive the file exactly
    EXPECT_EQ(got.stations[i].radius, 500.0);
  }
  EXPECT_EQ(got.start, expected.start);
  EXPECT_EQ(got.goal, expected.goal);
  const auto queries = core::crossing_queries(expected, 20, core::instance_seed(7, 1));
  ASSERT_EQ(got.queries.size(), 20U);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    EXPECT_EQ(got.queries[i].start, queries[i].start);
    EXPECT_EQ(got.queries[i].goal, queries[i].goal);
  }

  // The same command gives the same file.
  const fs::path again = dir.path() / "again.json";
  ASSERT_EQ(
      run_cellfly("generate --layout hex --stations 300 --isd 900 --seed 7 --queries 20 --out '" + again.string() + "'")
          .exit_code,
      0);
  EXPECT_EQ(read_file(file), read_file(again));

  // And the file is a network `plan` answers every query of.
  const auto plan = run_cellfly("plan '" + file.string() + "' --method global");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_NE(plan.out.find("queries: 20"), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("query 19:"), std::string::npos) << plan.out;
}

TEST(GenerateCommand, MissionQueriesAndUniformBoxes) {
  const TempDir dir;
  const fs::path file = dir.path() / "u.json";
  ASSERT_EQ(
      run_cellfly("generate --stations 800 --seed 3 --queries 15 --query-band 3000,6000 --out '" + file.string() + "'")
          .exit_code,
      0);
  const core::Scenario sc = core::load_scenario(file);
  ASSERT_EQ(sc.queries.size(), 15U);
  for (const core::Query& q : sc.queries) {
    const double d = (q.goal - q.start).norm();
    EXPECT_GE(d, 3000.0 - 500.0);
    EXPECT_LE(d, 6000.0 + 500.0);
  }
  // Two stations per km^2 by default: 800 stations in a 20 km square.
  for (const core::Station& s : sc.stations) {
    EXPECT_GE(s.position.minCoeff(), 0.0);
    EXPECT_LE(s.position.maxCoeff(), 20000.0);
  }
  const fs::path box = dir.path() / "box.json";
  ASSERT_EQ(run_cellfly("generate --stations 100 --width 3000 --height 1000 --out '" + box.string() + "'").exit_code,
            0);
  for (const core::Station& s : core::load_scenario(box).stations) {
    EXPECT_LE(s.position.x(), 3000.0);
    EXPECT_LE(s.position.y(), 1000.0);
  }
}

TEST(GenerateCommand, WritesToStdout) {
  const auto r = run_cellfly("generate --stations 5 --seed 2 --out -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(core::parse_scenario(r.out).stations.size(), 5U);
  EXPECT_NE(r.err.find("generated uniform-L5-seed2 (5 stations)"), std::string::npos) << r.err;
}

TEST(GenerateCommand, BadOptionsGiveOneLineAndNoFile) {
  const TempDir dir;
  const fs::path file = dir.path() / "bad.json";
  for (const std::string options :
       {"--stations 0", "--radius -5", "--radius nan", "--layout hex --holes 1", "--layout hex --jitter 2",
        "--layout grid", "--layout hex --isd 0", "--density 0", "--queries 3 --query-band 5000,1000",
        "--stations 20 --queries 3 --query-band 1e9,2e9", "--query-band 1,2,3"}) {
    const auto r = run_cellfly("generate " + options + " --out '" + file.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << options << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << options;
    EXPECT_FALSE(fs::exists(file)) << options;
  }
}

}  // namespace
}  // namespace cellfly::test
