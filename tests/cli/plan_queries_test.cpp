#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

using nlohmann::json;

// Four unit-ish disks in an L, and one far away (unreachable).
const char* kNetwork = R"({"name": "ell", "stations": [[0, 0], [800, 0], [1600, 0], [1600, 800], [5000, 5000]],
  "radius": 500, "start": [0, 0], "goal": [1600, 800])";

const char* kQueries = R"([{"start": [-300, 100], "goal": [1700, 1000]},
  {"start": [1600, 900], "goal": [0, -200]},
  {"start": [800, 0], "goal": [800, 0]},
  {"start": [0, 0], "goal": [5000, 5100]},
  {"start": [3000, 3000], "goal": [0, 0]}])";

// Equal JSON values, numbers to 1e-9 relative (the comparison is between processes; the test
// is about the plans, not the last bits of a double's decimal text).
void expect_same_json(const json& a, const json& b, const std::string& at) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>();
    const double y = b.get<double>();
    EXPECT_LE(std::abs(x - y), 1e-9 * std::max({1.0, std::abs(x), std::abs(y)})) << at;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << at;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << at;
    for (auto it = a.begin(); it != a.end(); ++it) {
      ASSERT_TRUE(b.contains(it.key())) << at << "." << it.key();
      expect_same_json(it.value(), b[it.key()], at + "." + it.key());
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << at;
    for (std::size_t i = 0; i < a.size(); ++i) expect_same_json(a[i], b[i], at + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(a, b) << at;
  }
}

json without_timing(json doc) {
  doc.erase("wall_time_s");
  return doc;
}

// The single plan of one query: the scenario written again with that start and goal.
json single_plan(const TempDir& dir, const json& query, const std::string& method, const std::string& extra) {
  json sc = json::parse(std::string(kNetwork) + "}");
  sc["start"] = query["start"];
  sc["goal"] = query["goal"];
  const auto file = dir.write("ell.json", sc.dump());
  const CommandResult r = run_cellfly("plan '" + file.string() + "' --method " + method + extra + " --json -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

// Returns the batch's answers. `extra`: more options for every plan.
json expect_each_equals_a_single_plan(const std::string& method, const std::string& extra = "") {
  TempDir dir;
  const auto scenario = dir.write("ell.json", std::string(kNetwork) + "}");
  const auto queries = dir.write("q.json", kQueries);
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --method " + method + extra + " --queries '" +
                                      queries.string() + "' --json -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["method"], method);
  EXPECT_EQ(doc["scenario"], "ell");
  const json list = json::parse(kQueries);
  EXPECT_EQ(doc["queries"].size(), list.size());
  if (doc["queries"].size() != list.size()) return {};
  // The human summary on stderr: a header and one line per query, and under each of the two
  // infeasible queries (3: disconnected, 4: start uncovered) one indented line of diagnosis.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), static_cast<long>(list.size()) + 1 + 2);
  EXPECT_NE(r.err.find("\n  least outage to connect start and goal: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\n  start uncovered: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("query 4: "), std::string::npos);
  for (std::size_t i = 0; i < list.size(); ++i) {
    SCOPED_TRACE(i);
    json got = doc["queries"][i];
    EXPECT_EQ(got["start"], list[i]["start"]);
    EXPECT_EQ(got["goal"], list[i]["goal"]);
    got.erase("start");
    got.erase("goal");
    got["scenario"] = "ell";
    got["radii"] = doc["radii"];  // given once for the network, not per query
    expect_same_json(without_timing(got), without_timing(single_plan(dir, list[i], method, extra)), "query");
  }
  EXPECT_TRUE(doc["queries"][0]["feasible"].get<bool>());
  EXPECT_EQ(doc["queries"][3]["reason"], "disconnected");
  EXPECT_EQ(doc["queries"][4]["reason"], "start-uncovered");
  return doc;
}

TEST(PlanQueries, GlobalAnswersEachQueryAsASinglePlanWould) { expect_each_equals_a_single_plan("global"); }

// Either search, forced for every plan, answers as a single plan with it would, and the two
// agree (the same plans to 1e-9; the network search itself is compared with visibility in
// tests/core/global).
TEST(PlanQueries, GlobalSearchesChosenOnTheCommandLineAgree) {
  const json by_mesh = expect_each_equals_a_single_plan("global", " --global-search intervals");
  const json by_corners = expect_each_equals_a_single_plan("global", " --global-search corners");
  ASSERT_FALSE(by_mesh.is_null());
  ASSERT_FALSE(by_corners.is_null());
  ASSERT_EQ(by_mesh["queries"].size(), by_corners["queries"].size());
  for (std::size_t i = 0; i < by_mesh["queries"].size(); ++i) {
    SCOPED_TRACE(i);
    expect_same_json(without_timing(by_mesh["queries"][i]), without_timing(by_corners["queries"][i]), "query");
  }
}

TEST(PlanQueries, UnknownGlobalSearchExitsTwo) {
  TempDir dir;
  const auto scenario = dir.write("ell.json", std::string(kNetwork) + "}");
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --method global --global-search fastest");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("--global-search"), std::string::npos) << r.err;
}
TEST(PlanQueries, PaperPlansEachQuerySeparately) { expect_each_equals_a_single_plan("paper"); }

TEST(PlanQueries, QueriesInsideTheScenario) {
  TempDir dir;
  const auto scenario = dir.write("ell.json", std::string(kNetwork) + ", \"queries\": " + kQueries + "}");
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --method global");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 6 + 2);  // and two lines of diagnosis
  EXPECT_NE(r.out.find("queries: 5"), std::string::npos);
  EXPECT_NE(r.out.find("query 0: (-300, 100) -> (1700, 1000)   feasible: yes"), std::string::npos);
  EXPECT_NE(r.out.find("query 3: (0, 0) -> (5000, 5100)   feasible: no (disconnected)"), std::string::npos);
}

TEST(PlanQueries, SvgDrawsEveryFeasibleQuery) {
  TempDir dir;
  const auto scenario = dir.write("ell.json", std::string(kNetwork) + "}");
  const auto queries = dir.write("q.json", R"([{"start": [-300, 100], "goal": [1700, 1000]},
    {"start": [1600, 900], "goal": [0, -200]}, {"start": [0, 0], "goal": [5000, 5100]}])");
  const auto svg = dir.path() / "q.svg";
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --method global --queries '" +
                                      queries.string() + "' --svg '" + svg.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_file(svg);
  std::size_t lines = 0;
  for (auto at = text.find("<polyline"); at != std::string::npos; at = text.find("<polyline", at + 1)) ++lines;
  EXPECT_EQ(lines, 2u);  // the two feasible queries; the third is disconnected
  EXPECT_NE(text.find("query 0"), std::string::npos);
  EXPECT_NE(text.find("query 1"), std::string::npos);
  EXPECT_EQ(text.find("query 2"), std::string::npos);
}

TEST(PlanQueries, BadQueriesFileExitsTwoWithOneLine) {
  TempDir dir;
  const auto scenario = dir.write("ell.json", std::string(kNetwork) + "}");
  const auto out_json = dir.path() / "never.json";
  const auto bad = dir.write("q.json", R"([{"start": [0, 0], "goal": [1, "x"]}])");
  CommandResult r = run_cellfly("plan '" + scenario.string() + "' --method global --queries '" + bad.string() +
                                "' --json '" + out_json.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "cellfly: error: " + bad.string() + ": queries[0].goal[1] must be a number, got string\n");
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(std::filesystem::exists(out_json));

  r = run_cellfly("plan '" + scenario.string() + "' --queries '" + (dir.path() / "none.json").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "cellfly: error: " + (dir.path() / "none.json").string() + ": no such file\n");
}

}  // namespace
}  // namespace cellfly::test
