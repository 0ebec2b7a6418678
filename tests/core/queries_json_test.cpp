#include <gtest/gtest.h>

#include <string>

#include "cellfly/core/scenario_json.hpp"

namespace cellfly::core {
namespace {

std::string message_of(const std::string& text) {
  try {
    (void)parse_queries(text, "q.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(QueriesJson, ReadsEveryPairInOrder) {
  const auto q = parse_queries(R"([{"start": [0, 1.5], "goal": [-2, 3]}, {"goal": [7, 8], "start": [5, 6]}])");
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0].start, Vec2(0.0, 1.5));
  EXPECT_EQ(q[0].goal, Vec2(-2.0, 3.0));
  EXPECT_EQ(q[1].start, Vec2(5.0, 6.0));
  EXPECT_EQ(q[1].goal, Vec2(7.0, 8.0));
}

TEST(QueriesJson, BadFilesGiveOneLineNamingTheFile) {
  EXPECT_EQ(message_of(""), "q.json: empty file (expected a JSON array)");
  EXPECT_EQ(message_of(R"({"start": [0, 0], "goal": [1, 0]})"),
            R"(q.json: the top level must be an array of {"start": [x, y], "goal": [x, y]}, got object)");
  EXPECT_EQ(message_of("[]"), "q.json: queries is empty: at least one query is needed");
  EXPECT_EQ(message_of("[3]"), R"(q.json: queries[0] must be an object with "start" and "goal", got number)");
  EXPECT_EQ(message_of(R"([{"goal": [1, 0]}])"), R"(q.json: queries[0] has no "start")");
  EXPECT_EQ(message_of(R"([{"start": [0, 0], "goal": [1]}])"),
            "q.json: queries[0].goal must be [x, y], got an array of 1");
  EXPECT_EQ(message_of(R"([{"start": [0, null], "goal": [1, 0]}])"),
            "q.json: queries[0].start[1] must be a number, got null (NaN and infinite values are not allowed)");
  EXPECT_EQ(message_of(R"([{"start": [0, 0], "goal": [2e9, 0]}])"),
            "q.json: queries[0].goal[0] = 2e+09 is out of range (|x| <= 1e9 m)");
  EXPECT_EQ(message_of("[{").rfind("q.json: not valid JSON: parse error at line 1, column 3: ", 0), 0u)
      << message_of("[{");
}

TEST(QueriesJson, MissingFileIsNamed) {
  try {
    (void)load_queries("/nonexistent/cellfly/q.json");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/cellfly/q.json: no such file");
  }
}

TEST(QueriesJson, ScenarioQueriesSurviveTheRoundTrip) {
  const Scenario sc = parse_scenario(
      R"({"stations": [[0, 0], [800, 0]], "radius": 500, "start": [0, 0], "goal": [800, 0],
          "queries": [{"start": [10, 20], "goal": [700, -30]}, {"start": [-100, 0], "goal": [0, 400]}]})");
  ASSERT_EQ(sc.queries.size(), 2u);
  EXPECT_EQ(sc.queries[1].start, Vec2(-100.0, 0.0));
  const Scenario again = parse_scenario(scenario_to_json(sc));
  ASSERT_EQ(again.queries.size(), 2u);
  EXPECT_EQ(again.queries[0].start, Vec2(10.0, 20.0));
  EXPECT_EQ(again.queries[0].goal, Vec2(700.0, -30.0));
  EXPECT_EQ(again.queries[1].goal, Vec2(0.0, 400.0));
}

}  // namespace
}  // namespace cellfly::core
