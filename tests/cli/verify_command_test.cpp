#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

using nlohmann::json;

TEST(VerifyCommand, JsonReportOnTheBundledScenario) {
  const CommandResult r = run_cellfly("verify '" + source_path("examples/scenarios/default.json") + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  ASSERT_TRUE(doc["feasible"].get<bool>());
  ASSERT_FALSE(doc["sequences"].empty());
  const json& s = doc["sequences"][0];
  for (const char* key : {"sequence", "planner_length", "ipopt_length", "ipopt_status", "nlopt_length",
                          "lower_bound", "certified_gap", "certificates", "verdict"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  for (const char* key : {"handover_regions", "inside", "proposition1", "kkt"}) {
    const std::string v = s["certificates"][key];
    EXPECT_TRUE(v == "pass" || v == "fail") << key;
  }
  EXPECT_LE(s["lower_bound"].get<double>(), s["planner_length"].get<double>() * (1 + 1e-12));
  EXPECT_NEAR(s["certified_gap"].get<double>(),
              std::max(0.0, s["planner_length"].get<double>() - s["lower_bound"].get<double>()), 1e-9);
  const std::string verdict = doc["verdict"];
  EXPECT_TRUE(verdict == "certified-optimal-for-sequence" || verdict == "suboptimal" ||
              verdict == "solver-disagreement");
  EXPECT_NE(r.err.find("verdict"), std::string::npos);  // the table went to stderr
}

TEST(VerifyCommand, BadInputExitsTwo) {
  TempDir dir;
  const auto bad = dir.write("bad.json", "{\"stations\": []}");
  const CommandResult r = run_cellfly("verify '" + bad.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos);
}

}  // namespace
}  // namespace cellfly::test
