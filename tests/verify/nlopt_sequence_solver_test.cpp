#include <gtest/gtest.h>

#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/verify/nlopt_sequence_solver.hpp"
#include "verify/hand_cases.hpp"

namespace cellfly::verify {
namespace {

using testing::HandCase;

void expect_optimal(const HandCase& c, const SequenceSolution& s, double rel_tol) {
  EXPECT_TRUE(s.success) << c.name << " " << s.solver << ": " << s.status << " " << s.formulation;
  EXPECT_TRUE(s.feasible) << c.name;
  EXPECT_NEAR(s.length, c.length, rel_tol * c.length) << c.name << " " << s.solver << " " << s.formulation;
  EXPECT_DOUBLE_EQ(s.length, core::polyline_length(s.points)) << c.name;
  EXPECT_EQ(s.points.front(), c.problem.start);
  EXPECT_EQ(s.points.back(), c.problem.goal);
  const double scale = c.problem.disks.front().radius;
  for (std::size_t n = 0; n < c.handovers.size(); ++n) {
    EXPECT_NEAR((s.points[n + 1] - c.handovers[n]).norm(), 0.0, 1e-5 * scale)
        << c.name << " " << s.solver << " u" << n + 1;
  }
  for (const Vec2& u : s.points) {
    EXPECT_LE(testing::distance_to_polyline(u, c.optimal_path), 1e-5 * scale) << c.name << " " << s.solver;
  }
}

std::vector<HandCase> all_cases() {
  std::vector<HandCase> cases = testing::hand_cases();
  const std::size_t n = cases.size();
  for (std::size_t i = 0; i < n; ++i) cases.push_back(testing::scaled(cases[i], 450.0, {4.5e5, 5.2e6}));
  return cases;
}

TEST(NloptSequenceSolver, SlsqpOnHandSolvedCases) {
  for (const HandCase& c : all_cases()) {
    const core::paper::AlternatingResult planner = core::paper::alternate_handovers(c.problem);
    const std::vector<Vec2> warm(planner.points.begin() + 1, planner.points.end() - 1);
    const SequenceSolution s = solve_with_nlopt(c.problem, &warm);
    EXPECT_EQ(s.solver, "nlopt-slsqp");
    expect_optimal(c, s, 1e-9);
    expect_optimal(c, solve_with_nlopt(c.problem), 1e-9);
  }
}

TEST(NloptSequenceSolver, CcsaqOnHandSolvedCases) {
  NloptSettings settings;
  settings.algorithm = NloptAlgorithm::Ccsaq;
  for (const HandCase& c : testing::hand_cases()) {
    const SequenceSolution s = solve_with_nlopt(c.problem, nullptr, settings);
    EXPECT_EQ(s.solver, "nlopt-ccsaq");
    expect_optimal(c, s, 1e-7);
  }
}

TEST(NloptSequenceSolver, CobylaWithoutGradientsOnHandSolvedCases) {
  NloptSettings settings;
  settings.algorithm = NloptAlgorithm::Cobyla;
  for (const HandCase& c : testing::hand_cases()) {
    const SequenceSolution s = solve_with_nlopt(c.problem, nullptr, settings);
    EXPECT_EQ(s.solver, "nlopt-cobyla");
    expect_optimal(c, s, 1e-7);
  }
}

TEST(NloptSequenceSolver, AlgorithmNames) {
  EXPECT_EQ(to_string(NloptAlgorithm::Slsqp), "nlopt-slsqp");
  EXPECT_EQ(to_string(NloptAlgorithm::Ccsaq), "nlopt-ccsaq");
  EXPECT_EQ(to_string(NloptAlgorithm::Cobyla), "nlopt-cobyla");
}

}  // namespace
}  // namespace cellfly::verify
