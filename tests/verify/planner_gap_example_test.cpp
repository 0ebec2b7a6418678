#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/verify/ipopt_sequence_solver.hpp"
#include "cellfly/verify/verifier.hpp"

namespace cellfly::verify {
namespace {

// examples/scenarios/planner-gap-smallest.json is the smallest instance found by
// tests/bench/planner_gap_study (docs/verification.md): its stations, in file order, are the
// association sequence on which the paper's alternating iteration stops above the optimum.
core::Scenario gap_example() {
  return core::load_scenario(std::string(CELLFLY_SOURCE_DIR) + "/examples/scenarios/planner-gap-smallest.json");
}

std::vector<int> file_order(const core::Scenario& sc) {
  std::vector<int> s(sc.stations.size());
  std::iota(s.begin(), s.end(), 0);
  return s;
}

TEST(PlannerGapExample, AlternatingIterationStopsAboveTheIpoptOptimum) {
  const core::Scenario sc = gap_example();
  const core::SequenceProblem problem = core::make_sequence_problem(sc, file_order(sc));
  const core::paper::AlternatingResult planner = core::paper::alternate_handovers(problem);
  ASSERT_TRUE(planner.converged);
  const std::vector<Vec2> warm(planner.points.begin() + 1, planner.points.end() - 1);
  const SequenceSolution ipopt = solve_with_ipopt(problem, &warm);
  ASSERT_TRUE(ipopt.success) << ipopt.status;
  EXPECT_GT(planner.length, ipopt.length * (1.0 + 1e-6));
  EXPECT_LE(ipopt.lower_bound, ipopt.length * (1.0 + 1e-12));
}

// As `cellfly verify --no-bound` runs it: every simple sequence evaluated, the gap sequence
// among them reported suboptimal with a proved gap; the planner's own choice is another
// (shorter) sequence, on which the iteration is optimal.
TEST(PlannerGapExample, VerifierReportsSuboptimalWithAProvedGap) {
  const core::Scenario sc = gap_example();
  core::paper::SequenceSearchOptions exhaustive;
  exhaustive.branch_and_bound = false;
  const VerificationReport report = verify_scenario(sc, exhaustive);
  ASSERT_TRUE(report.plan.feasible());
  const auto row = std::find_if(report.sequences.begin(), report.sequences.end(),
                                [&](const SequenceVerification& v) { return v.sequence == file_order(sc); });
  ASSERT_NE(row, report.sequences.end());
  const SequenceVerification& v = *row;
  EXPECT_EQ(v.verdict, SequenceVerdict::Suboptimal);
  const SequenceSolution* ipopt = nullptr;
  for (const SequenceSolution& s : v.solutions) {
    if (s.solver == "ipopt") ipopt = &s;
  }
  ASSERT_NE(ipopt, nullptr);
  EXPECT_LE(v.lower_bound, ipopt->length * (1.0 + 1e-12));
  EXPECT_GT(v.planner_length, ipopt->length * (1.0 + 1e-6));
  EXPECT_GT(v.relative_gap, 1e-6);
  EXPECT_LE(v.solver_spread, 1e-7);
  EXPECT_NE(report.plan.sequence, file_order(sc));
  EXPECT_LT(report.plan.length, v.planner_length);
}

}  // namespace
}  // namespace cellfly::verify
