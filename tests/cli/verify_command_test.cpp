#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cli/run_command.hpp"
#include "support/hp_dual_bound.hpp"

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
  for (const char* key : {"sequence", "planner_length", "ipopt_length", "ipopt_status", "nlopt_length", "lower_bound",
                          "certified_gap", "certificates", "verdict"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  for (const char* key : {"handover_regions", "inside", "proposition1", "kkt"}) {
    const std::string v = s["certificates"][key];
    EXPECT_TRUE(v == "pass" || v == "fail") << key;
  }
  EXPECT_LE(s["lower_bound"].get<double>(), s["planner_length"].get<double>() * (1 + 1e-12));
  EXPECT_NEAR(s["certified_gap"].get<double>(),
              std::max(0.0, s["upper_bound"].get<double>() - s["lower_bound"].get<double>()), 1e-9);
  const std::string verdict = doc["verdict"];
  EXPECT_TRUE(verdict == "optimal-for-sequence" || verdict == "suboptimal" || verdict == "unproved" ||
              verdict == "infeasible-path");
  EXPECT_NE(r.err.find("verdict"), std::string::npos);  // the table went to stderr
}

// The certificate as data: per sequence the dual point, lower_bound = LB(dual) rounded down and
// upper_bound = the path's length rounded up. LB(dual) is recomputed here in 50 digits (the
// test's own code, support/hp_dual_bound.hpp): lower_bound lies below it, by rounding only.
TEST(VerifyCommand, JsonCertificateRecomputes) {
  namespace hp = cellfly::testing::hp;
  const std::string file = source_path("examples/scenarios/default.json");
  const CommandResult r = run_cellfly("verify '" + file + "' --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["method"], "paper");
  const core::Scenario sc = core::load_scenario(file);
  ASSERT_FALSE(doc["sequences"].empty());
  for (const json& s : doc["sequences"]) {
    for (const char* key : {"dual", "lower_bound", "upper_bound", "feasible", "exact", "rigorous", "checks"}) {
      ASSERT_TRUE(s.contains(key)) << key;
    }
    const std::vector<int> sequence = s["sequence"];
    const core::SequenceProblem p = core::make_sequence_problem(sc, sequence);
    std::vector<geometry::Vec2> y;
    for (const json& v : s["dual"]) y.emplace_back(v[0].get<double>(), v[1].get<double>());
    ASSERT_EQ(y.size(), sequence.size());
    const hp::Real recomputed = hp::dual_bound(p.start, p.goal, p.disks, y);
    const hp::Real reported(s["lower_bound"].get<double>());
    EXPECT_LE(reported, recomputed);
    EXPECT_LE(recomputed - reported, hp::Real(1e-12) * abs(recomputed)) << "sequence of " << sequence.size();
    EXPECT_LE(s["lower_bound"].get<double>(), s["upper_bound"].get<double>());
    EXPECT_EQ(s["rigorous"]["lower_bound"], s["lower_bound"]);
    for (const char* key : {"proposition1", "kkt"}) {
      const std::string v = s["checks"][key];
      EXPECT_TRUE(v == "pass" || v == "fail") << key;
    }
  }
  ASSERT_TRUE(doc.contains("global_lower_bound"));
  ASSERT_TRUE(doc.contains("optimal_over_all_sequences"));
  if (!doc["global_lower_bound"].is_null()) {
    EXPECT_LE(doc["global_lower_bound"].get<double>(), doc["sequences"][0]["upper_bound"].get<double>());
  }
  // The chosen sequence's path is the plan's: its 50-digit length is below upper_bound.
  std::vector<geometry::Vec2> waypoints;
  for (const json& v : doc["plan"]["waypoints"]) waypoints.emplace_back(v[0].get<double>(), v[1].get<double>());
  EXPECT_LE(hp::length(waypoints), hp::Real(doc["sequences"][0]["upper_bound"].get<double>()));
}

// The table keeps what is decided exactly, what is bounded rigorously and what is only checked
// numerically in separate columns, and says which is which.
TEST(VerifyCommand, TableSeparatesExactRigorousAndNumerical) {
  const CommandResult r = run_cellfly("verify '" + source_path("examples/scenarios/default.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* word : {"| exact", "| rigorous (directed rounding)", "| numerical checks", "| verdict"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << r.out;
  }
  EXPECT_EQ(r.out.find("certified-optimal"), std::string::npos) << r.out;
}

// --method M verifies M's own sequence and path (the plan command's answer for M).
TEST(VerifyCommand, MethodOneVerifiesItsOwnPath) {
  const std::string file = source_path("examples/scenarios/default.json");
  const CommandResult plan = run_cellfly("plan '" + file + "' --method method1 --json -");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const json planned = json::parse(plan.out);
  const CommandResult r = run_cellfly("verify '" + file + "' --method method1 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["method"], "method1");
  EXPECT_EQ(doc["plan"]["method"], "method1");
  ASSERT_EQ(doc["sequences"].size(), 1u);
  EXPECT_EQ(doc["sequences"][0]["sequence"], planned["sequence"]);
  EXPECT_EQ(doc["plan"]["waypoints"], planned["waypoints"]);
  EXPECT_DOUBLE_EQ(doc["sequences"][0]["planner_length"].get<double>(), planned["length"].get<double>());
}

TEST(VerifyCommand, UnknownMethodIsRefusedWithOneLine) {
  const CommandResult r =
      run_cellfly("verify '" + source_path("examples/scenarios/default.json") + "' --method nosuch");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("nosuch"), std::string::npos);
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
