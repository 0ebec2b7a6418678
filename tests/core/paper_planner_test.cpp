#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/core/paper/paper_planner.hpp"

namespace cellfly::core::paper {
namespace {

TEST(PaperPlanner, StraightThroughTwoDisks) {
  const Scenario sc = make_scenario({{0, 0}, {1.5, 0}}, 1.0, {-0.5, 0}, {2.0, 0});
  PaperPlanner planner;
  const PlanResult r = planner.plan(sc);
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.5, 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1}));
  ASSERT_EQ(r.handovers.size(), 1u);
  EXPECT_EQ(r.handovers[0].from, 0);
  EXPECT_EQ(r.handovers[0].to, 1);
  EXPECT_NEAR(r.time, 2.5 / sc.uav.speed, 1e-12);
}

// Tangent disks: the only handover point is the tangency point (1, 0), so the path is the
// straight segment (-0.5,0) -> (2.5,0) through it, length 3.
TEST(PaperPlanner, TangentDisksHandOverAtTheTouchingPoint) {
  const Scenario sc = make_scenario({{0, 0}, {2, 0}}, 1.0, {-0.5, 0}, {2.5, 0});
  PaperPlanner planner;
  const PlanResult r = planner.plan(sc);
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 3.0, 1e-9);
  ASSERT_EQ(r.handovers.size(), 1u);
  EXPECT_NEAR(r.handovers[0].point.x(), 1.0, 1e-9);
  EXPECT_NEAR(r.handovers[0].point.y(), 0.0, 1e-9);
}

// Tangent disks with start and goal off the axis: the path must bend at (1, 0):
// 2 * sqrt(0.5^2 + 0.5^2).
TEST(PaperPlanner, TangentDisksForceATurn) {
  const Scenario sc = make_scenario({{0, 0}, {2, 0}}, 1.0, {0.5, 0.5}, {1.5, 0.5});
  PaperPlanner planner;
  const PlanResult r = planner.plan(sc);
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(0.5), 1e-9);
  EXPECT_EQ(r.handovers[0].kind, HandoverKind::Turning);
}

TEST(PaperPlanner, StartEqualsGoal) {
  const Scenario sc = make_scenario({{0, 0}, {1.5, 0}}, 1.0, {0.2, 0.1}, {0.2, 0.1});
  PaperPlanner planner;
  const PlanResult r = planner.plan(sc);
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.length, 0.0);
  EXPECT_EQ(r.sequence.size(), 1u);
  EXPECT_TRUE(r.handovers.empty());
}

// Two stations at the same place: one disk twice. The straight path is inside it.
TEST(PaperPlanner, CoincidentStations) {
  const Scenario sc = make_scenario({{0, 0}, {0, 0}}, 1.0, {-0.5, 0}, {0.5, 0});
  PaperPlanner planner;
  const PlanResult r = planner.plan(sc);
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 1.0, 1e-12);
}

TEST(PaperPlanner, InfeasibleReasons) {
  PaperPlanner planner;
  EXPECT_EQ(planner.plan(make_scenario({{0, 0}}, 1.0, {5, 0}, {0, 0})).status, PlanStatus::StartUncovered);
  EXPECT_EQ(planner.plan(make_scenario({{0, 0}}, 1.0, {0, 0}, {5, 0})).status, PlanStatus::GoalUncovered);
  EXPECT_EQ(planner.plan(make_scenario({{0, 0}, {5, 0}}, 1.0, {0, 0}, {5, 0})).status, PlanStatus::Disconnected);
}

// Two routes around a hole: up through g1 (0,1.4)... the lower route through g2 is made
// longer by placing it further out. The planner must take the upper one.
TEST(PaperPlanner, PicksTheShorterOfTwoRoutes) {
  // start in g0 at (-1.5,0), goal in g3 at (1.5,0); g1 at (0, 1.2), g2 at (0, -1.6).
  const Scenario sc = make_scenario({{-1.5, 0}, {0, 1.2}, {0, -1.6}, {1.5, 0}}, 1.0, {-1.5, 0}, {1.5, 0});
  PaperPlanner planner;
  const PlanResult r = planner.plan(sc);
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1, 3}));
  EXPECT_GE(r.stats.sequences_evaluated, 1);
}

}  // namespace
}  // namespace cellfly::core::paper
