#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/verify/ipopt_sequence_solver.hpp"
#include "cellfly/verify/verifier.hpp"
#include "support/hp_dual_bound.hpp"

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
  EXPECT_LE(ipopt.lower_bound, ipopt.length);
  // Proposition 1 is not sufficient: the stalled path, 5% too long, satisfies it (its two
  // handover points coincide at a corner); only KKT tells it from the optimum.
  const geometry::PathCertificate stalled =
      geometry::certify_path(problem.start, problem.goal, problem.disks, planner.points);
  EXPECT_TRUE(stalled.inside.pass);
  EXPECT_TRUE(stalled.proposition1.pass);
  EXPECT_FALSE(stalled.kkt.pass);
  const geometry::PathCertificate optimum =
      geometry::certify_path(problem.start, problem.goal, problem.disks, ipopt.points);
  EXPECT_TRUE(optimum.proposition1.pass);
  EXPECT_TRUE(optimum.kkt.pass);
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

// Every sequence of the exhaustive run: the reported lower bound is at most the length (in
// double and in 50 digits) of every solver path lying exactly in its disks, so at most the
// exact optimum. (With the former double-arithmetic bound it lay above the optima by 1.0e-13 m
// and 4.9e-14 m here.) A path a hair outside its disks can be shorter than the optimum: NLopt's
// on the 3-station sequence is, by 2.5e-11 m, and is not compared.
TEST(PlannerGapExample, LowerBoundsNeverAboveTheOptima) {
  namespace hp = cellfly::testing::hp;
  const core::Scenario sc = gap_example();
  core::paper::SequenceSearchOptions exhaustive;
  exhaustive.branch_and_bound = false;
  const VerificationReport report = verify_scenario(sc, exhaustive);
  ASSERT_FALSE(report.sequences.empty());
  for (const SequenceVerification& v : report.sequences) {
    const core::SequenceProblem problem = core::make_sequence_problem(sc, v.sequence);
    EXPECT_LE(v.lower_bound, v.upper_bound);
    int exact_comparisons = 0;
    for (const SequenceSolution& s : v.solutions) {
      if (!hp::strictly_feasible(problem.start, problem.goal, problem.disks, s.points)) continue;
      EXPECT_LE(v.lower_bound, s.length) << s.solver;
      EXPECT_LE(hp::Real(v.lower_bound), hp::length(s.points)) << s.solver;
      ++exact_comparisons;
    }
    EXPECT_GT(exact_comparisons, 0) << "sequence of " << v.sequence.size();
  }
}

}  // namespace
}  // namespace cellfly::verify
