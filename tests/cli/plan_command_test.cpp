#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

using nlohmann::json;

const char* kTwoDisks = R"({"stations": [[0, 0], [1.5, 0]], "radius": 1, "start": [-0.5, 0], "goal": [2, 0]})";

TEST(PlanCommand, JsonOnStdoutIsOneObjectWithTheRequiredFields) {
  TempDir dir;
  const auto scenario = dir.write("two.json", kTwoDisks);
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);  // throws if stdout holds anything but one JSON value
  ASSERT_TRUE(doc.is_object());
  EXPECT_TRUE(doc["feasible"].get<bool>());
  EXPECT_NEAR(doc["length"].get<double>(), 2.5, 1e-12);
  EXPECT_NEAR(doc["time"].get<double>(), 2.5 / 30.0, 1e-12);
  EXPECT_EQ(doc["sequence"], json::array({0, 1}));
  EXPECT_EQ(doc["waypoints"].size(), 3u);
  EXPECT_EQ(doc["waypoints"][0], json::array({-0.5, 0.0}));
  EXPECT_EQ(doc["handovers"].size(), 1u);
  EXPECT_EQ(doc["handovers"][0]["from"], 0);
  EXPECT_EQ(doc["handovers"][0]["to"], 1);
  EXPECT_EQ(doc["handovers"][0]["kind"], "non-turning");
  EXPECT_EQ(doc["method"], "paper");
  EXPECT_TRUE(doc.contains("iterations"));
  EXPECT_GE(doc["sequences_evaluated"].get<long>(), 1);
  EXPECT_NE(r.err.find("length"), std::string::npos);  // the human summary went to stderr
}

TEST(PlanCommand, HumanSummaryWithoutJson) {
  TempDir dir;
  const auto scenario = dir.write("two.json", kTwoDisks);
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("feasible: yes"), std::string::npos);
  EXPECT_NE(r.out.find("length: 2.5 m"), std::string::npos);
}

TEST(PlanCommand, InfeasibleIsAnAnswerNotAnError) {
  TempDir dir;
  const auto scenario =
      dir.write("gap.json", R"({"stations": [[0, 0], [5, 0]], "radius": 1, "start": [0, 0], "goal": [5, 0]})");
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_FALSE(doc["feasible"].get<bool>());
  EXPECT_EQ(doc["reason"], "disconnected");
}

TEST(PlanCommand, WritesJsonAndSvgFiles) {
  TempDir dir;
  const auto scenario = dir.write("two.json", kTwoDisks);
  const auto out_json = dir.path() / "r.json";
  const auto out_svg = dir.path() / "r.svg";
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --json '" + out_json.string() + "' --svg '" +
                                      out_svg.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(json::parse(read_file(out_json))["length"].get<double>(), 2.5, 1e-12);
  const std::string svg = read_file(out_svg);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);  // the trajectory
  const bool scale_label = svg.find(" m</text>") != std::string::npos || svg.find(" km</text>") != std::string::npos;
  EXPECT_TRUE(scale_label);
}

TEST(PlanCommand, BadInputExitsTwoWithOneLineNamingTheFile) {
  TempDir dir;
  const auto scenario =
      dir.write("bad.json", R"({"stations": [[0, 0]], "radius": -1, "start": [0, 0], "goal": [0, 0]})");
  const auto out_json = dir.path() / "never.json";
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --json '" + out_json.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos);
  EXPECT_NE(r.err.find("radius"), std::string::npos);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_FALSE(std::filesystem::exists(out_json));
}

TEST(PlanCommand, UnknownMethodIsBadInput) {
  TempDir dir;
  const auto scenario = dir.write("two.json", kTwoDisks);
  const CommandResult r = run_cellfly("plan '" + scenario.string() + "' --method nonsense");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown method"), std::string::npos);
}

TEST(DemoCommand, PlansTheBundledScenarioAndWritesOutputs) {
  TempDir dir;
  const CommandResult r = run_cellfly("demo --out '" + (dir.path() / "demo").string() + "' --scenario '" +
                                      source_path("examples/scenarios/default.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(read_file(dir.path() / "demo" / "plan.json"));
  EXPECT_TRUE(doc["feasible"].get<bool>());
  // Never shorter than the straight take-off to landing distance.
  const auto& w = doc["waypoints"];
  const double dx = w.back()[0].get<double>() - w.front()[0].get<double>();
  const double dy = w.back()[1].get<double>() - w.front()[1].get<double>();
  EXPECT_GE(doc["length"].get<double>(), std::hypot(dx, dy));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "demo" / "plan.svg"));
}

}  // namespace
}  // namespace cellfly::test
