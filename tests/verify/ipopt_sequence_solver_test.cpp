#include <gtest/gtest.h>

#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/verify/dual_bound.hpp"
#include "cellfly/verify/ipopt_sequence_solver.hpp"
#include "cellfly/verify/path_feasibility.hpp"
#include "verify/hand_cases.hpp"

namespace cellfly::verify {
namespace {

using testing::HandCase;

std::vector<HandCase> all_cases() {
  std::vector<HandCase> cases = testing::hand_cases();
  const std::size_t n = cases.size();
  for (std::size_t i = 0; i < n; ++i) cases.push_back(testing::scaled(cases[i], 450.0, {4.5e5, 5.2e6}));
  return cases;
}

void expect_optimal(const HandCase& c, const SequenceSolution& s) {
  const double scale = c.problem.disks.front().radius;
  EXPECT_TRUE(s.success) << c.name << ": " << s.status << " " << s.formulation;
  EXPECT_TRUE(s.feasible) << c.name;
  EXPECT_EQ(s.solver, "ipopt");
  EXPECT_NEAR(s.length, c.length, 1e-9 * c.length) << c.name << " " << s.formulation;
  EXPECT_DOUBLE_EQ(s.length, core::polyline_length(s.points)) << c.name;
  ASSERT_EQ(s.points.size(), c.problem.disks.size() + 1) << c.name;
  EXPECT_EQ(s.points.front(), c.problem.start);
  EXPECT_EQ(s.points.back(), c.problem.goal);
  for (std::size_t n = 0; n < c.handovers.size(); ++n) {
    EXPECT_NEAR((s.points[n + 1] - c.handovers[n]).norm(), 0.0, 1e-6 * scale) << c.name << " u" << n + 1;
  }
  for (const Vec2& u : s.points) {
    EXPECT_LE(testing::distance_to_polyline(u, c.optimal_path), 1e-6 * scale) << c.name;
  }
  // The solver's own certificate, recomputed here from its multipliers.
  const DualBound lb = dual_lower_bound(c.problem, s.multipliers);
  EXPECT_LE(lb.lower_bound, c.length * (1.0 + 1e-12)) << c.name;
  EXPECT_GE(lb.lower_bound, c.length * (1.0 - 1e-8)) << c.name;
  EXPECT_GE(s.wall_time_s, 0.0);
}

TEST(IpoptSequenceSolver, HandSolvedCasesWithoutWarmStart) {
  for (const HandCase& c : all_cases()) expect_optimal(c, solve_with_ipopt(c.problem));
}

TEST(IpoptSequenceSolver, HandSolvedCasesFromThePlannersPoints) {
  for (const HandCase& c : all_cases()) {
    const core::paper::AlternatingResult planner = core::paper::alternate_handovers(c.problem);
    const std::vector<Vec2> warm(planner.points.begin() + 1, planner.points.end() - 1);
    expect_optimal(c, solve_with_ipopt(c.problem, &warm));
  }
}

TEST(IpoptSequenceSolver, SingleDiskIsTheStraightSegment) {
  const SequenceProblem p{{0.0, 0.0}, {0.6, 0.8}, {{{0.0, 0.0}, 1.0}}};
  const SequenceSolution s = solve_with_ipopt(p);
  EXPECT_TRUE(s.success);
  EXPECT_DOUBLE_EQ(s.length, 1.0);
}

TEST(IpoptSequenceSolver, IllPosedProblemsThrow) {
  const Vec2 o(0.0, 0.0);
  EXPECT_THROW(solve_with_ipopt({o, o, {}}), std::invalid_argument);
  // Disjoint disks: empty lens.
  EXPECT_THROW(solve_with_ipopt({o, {3.0, 0.0}, {{o, 1.0}, {{3.0, 0.0}, 1.0}}}), std::invalid_argument);
  // Start outside the first disk.
  EXPECT_THROW(solve_with_ipopt({{-2.0, 0.0}, {1.0, 0.0}, {{o, 1.0}, {{1.0, 0.0}, 1.0}}}), std::invalid_argument);
}

TEST(IpoptSequenceSolver, PointsAHairOutsideAreClampedAndReported) {
  // A warm start far outside its lens is fine (Ipopt moves it); the returned points are always
  // checked, and the result is feasible with a non-positive violation up to tolerance.
  const HandCase c = testing::hand_cases()[2];
  const std::vector<Vec2> far{{5.0, 5.0}, {-3.0, 4.0}};
  const SequenceSolution s = solve_with_ipopt(c.problem, &far);
  EXPECT_TRUE(s.feasible);
  EXPECT_LE(s.max_violation, geometry::slack(1.0));
  EXPECT_NEAR(s.length, c.length, 1e-9 * c.length);
  EXPECT_TRUE(check_feasibility(c.problem, s.points).feasible);
}

}  // namespace
}  // namespace cellfly::verify
