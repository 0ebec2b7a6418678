#include "cellfly/core/global/global_network.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cellfly/core/global/global_planner.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "core/global/path_checks.hpp"

namespace cellfly::core::global {
namespace {

using cellfly::testing::expect_valid_global_path;

// Plans with both searches (over the navigation mesh and over the corner graph), which must
// agree; returns the corner graph's answer.
PlanResult solve(const std::vector<Disk>& disks, Vec2 s, Vec2 t) {
  GlobalOptions intervals;
  intervals.search = GlobalOptions::Search::Intervals;
  GlobalOptions corners;
  corners.search = GlobalOptions::Search::Corners;
  corners.landmarks_from_corners = 0;
  const PlanResult by_mesh = GlobalNetwork(disks, {}, intervals).query(s, t);
  PlanResult r = GlobalNetwork(disks, {}, corners).query(s, t);
  EXPECT_EQ(r.status, by_mesh.status);
  if (r.feasible()) {
    expect_valid_global_path(disks, s, t, r);
    EXPECT_NEAR(r.length, by_mesh.length, 1e-12 * std::max(1.0, r.length));
    EXPECT_EQ(r.sequence, by_mesh.sequence);
  }
  return r;
}

TEST(GlobalNetwork, StraightThroughTwoDisks) {
  const PlanResult r = solve({{{0.0, 0.0}, 1.0}, {{1.5, 0.0}, 1.0}}, {-0.5, 0.0}, {2.0, 0.0});
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.5, 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1}));
  ASSERT_EQ(r.handovers.size(), 1u);
  EXPECT_NEAR(r.handovers[0].point.x(), 0.75, 1e-12);  // the radical axis x = 0.75
  EXPECT_EQ(r.handovers[0].kind, HandoverKind::NonTurning);
}

// Unit disks at (0,0), (1.6,0); start and goal below the waist: the path turns at the lower
// lens corner (0.8, -0.6). Length 2 sqrt(0.8^2 + 0.3^2).
TEST(GlobalNetwork, TurnsAtLensCorner) {
  const PlanResult r = solve({{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}}, {0.0, -0.9}, {1.6, -0.9});
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(0.73), 1e-12);
  ASSERT_EQ(r.handovers.size(), 1u);
  EXPECT_NEAR(r.handovers[0].point.x(), 0.8, 1e-12);
  EXPECT_NEAR(r.handovers[0].point.y(), -0.6, 1e-12);
  EXPECT_EQ(r.handovers[0].kind, HandoverKind::Turning);
}

// L-shaped chain (0,0), (1.6,0), (1.6,1.6): corners (0.8, 0.6) and (1.0, 0.8) (KKT checked by
// hand in alternating_iteration_test); length 2 sqrt(1.7^2 + 0.6^2) + sqrt(0.2^2 + 0.2^2).
TEST(GlobalNetwork, CorridorOfLensCorners) {
  const PlanResult r = solve({{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}, {{1.6, 1.6}, 1.0}}, {-0.9, 0.0}, {1.6, 2.5});
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(3.25) + std::sqrt(0.08), 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(r.handovers.size(), 2u);
  EXPECT_NEAR((r.handovers[0].point - Vec2(0.8, 0.6)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.handovers[1].point - Vec2(1.0, 0.8)).norm(), 0.0, 1e-12);
}

// Six unit disks on a hexagon of circumradius 1.8 leave a hole at the centre (radius 0.8 to
// 1.123). From the centre of the left disk to the centre of the right one the path wraps the
// hole through three inner lens corners, at radius rho = 1.8 cos 30deg - sqrt(1 - 0.9^2) and
// angles 150, 90, 30 deg (or the mirror image): length 2 |s - c150| + 2 rho.
TEST(GlobalNetwork, GoesAroundAHole) {
  std::vector<Disk> ring;
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    ring.push_back({{1.8 * std::cos(a), 1.8 * std::sin(a)}, 1.0});
  }
  const double rho = 0.9 * std::sqrt(3.0) - std::sqrt(0.19);
  const Vec2 c150(-rho * std::sqrt(3.0) / 2.0, rho / 2.0);
  const Vec2 s(-1.8, 0.0);
  const PlanResult r = solve(ring, s, {1.8, 0.0});
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.0 * (s - c150).norm() + 2.0 * rho, 1e-12);
  int turning = 0;
  for (const Handover& h : r.handovers) {
    if (h.kind != HandoverKind::Turning) continue;
    ++turning;
    EXPECT_NEAR(h.point.norm(), rho, 1e-12);
  }
  EXPECT_EQ(turning, 3);
  EXPECT_EQ(r.sequence.size(), 4u);  // left, upper-left, upper-right, right (or the lower ones)
}

// Radii 2 and 1.5 at distance 3, with a small disk inside the first: the portal lies on the
// radical axis x = 10.75/6, half chord sqrt(4 - x^2); start and goal below the waist bend at
// the lower corner. The nested disk has no cell and never appears in the sequence.
TEST(GlobalNetwork, UnequalRadiiWithNestedDisk) {
  const std::vector<Disk> disks{{{0.0, 0.0}, 2.0}, {{3.0, 0.0}, 1.5}, {{0.5, -0.5}, 0.6}};
  const double x = 10.75 / 6.0;
  const Vec2 corner(x, -std::sqrt(4.0 - x * x));
  const Vec2 s(0.0, -1.9);
  const Vec2 t(3.0, -1.4);
  const PlanResult r = solve(disks, s, t);
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, (s - corner).norm() + (corner - t).norm(), 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1}));
  ASSERT_EQ(r.handovers.size(), 1u);
  EXPECT_NEAR((r.handovers[0].point - corner).norm(), 0.0, 1e-12);
}

TEST(GlobalNetwork, TangentDisksPassThroughTheTouchingPoint) {
  const PlanResult r = solve({{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}}, {-0.5, 0.5}, {2.5, -0.5});
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(1.5 * 1.5 + 0.5 * 0.5), 1e-12);
  ASSERT_EQ(r.handovers.size(), 1u);
  EXPECT_NEAR((r.handovers[0].point - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  // Bent at the touching point unless start, point and goal are collinear.
  const PlanResult bent = solve({{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}}, {0.0, 0.9}, {2.0, 0.9});
  ASSERT_TRUE(bent.feasible());
  EXPECT_NEAR(bent.length, 2.0 * std::sqrt(1.0 + 0.81), 1e-12);
  EXPECT_EQ(bent.handovers[0].kind, HandoverKind::Turning);
}

TEST(GlobalNetwork, StartAndGoalOnTheBoundary) {
  const std::vector<Disk> disks{{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}};
  // On the circles, far ends: straight.
  EXPECT_NEAR(solve(disks, {-1.0, 0.0}, {2.6, 0.0}).length, 3.6, 1e-12);
  // From one lens corner to the other: along the portal itself.
  const PlanResult along = solve(disks, {0.8, 0.6}, {0.8, -0.6});
  ASSERT_TRUE(along.feasible());
  EXPECT_NEAR(along.length, 1.2, 1e-12);
  // From a corner to the bottom of the far disk: straight, the corner sees all of disk 1.
  EXPECT_NEAR(solve(disks, {0.8, 0.6}, {1.6, -1.0}).length, std::hypot(0.8, 1.6), 1e-12);
  // From the top of disk 0 to the bottom of disk 1: bends at the lower corner? No: the
  // segment (0,1) -> (1.6,-1) crosses x = 0.8 at y = 0, inside the lens.
  EXPECT_NEAR(solve(disks, {0.0, 1.0}, {1.6, -1.0}).length, std::hypot(1.6, 2.0), 1e-12);
  // Start on the portal (the radical axis x = 0.8), goal below disk 0's bottom-left.
  const Vec2 s(0.8, 0.0);
  const Vec2 t(-0.6, -0.8);
  EXPECT_NEAR(solve(disks, s, t).length, (s - t).norm(), 1e-12);
}

TEST(GlobalNetwork, StartEqualsGoal) {
  const PlanResult r = solve({{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}}, {0.8, 0.2}, {0.8, 0.2});
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.length, 0.0);
  EXPECT_EQ(r.waypoints.size(), 2u);
  EXPECT_TRUE(r.handovers.empty());
}

// A U of unit disks 1.6 apart (arms at x = 0 and x = 4.8, bottom at y = -4.8) with a spur of
// two disks from the left arm towards the right one, joined to the arm by a single lens (a
// bridge of the cell graph) and ending 0.2 short of it. From the top of the left arm to the top
// of the right one the path runs round the U; the spur points at the goal, so a search by
// distance would try it, but it lies off the bridge forest's path and is not entered. The
// optimum is the U's own: the same length as without the spur.
TEST(GlobalNetwork, DeadEndSpurIsNotEntered) {
  std::vector<Disk> u;
  for (double y : {0.0, -1.6, -3.2, -4.8}) u.push_back({{0.0, y}, 1.0});
  for (double x : {1.6, 3.2}) u.push_back({{x, -4.8}, 1.0});
  for (double y : {-4.8, -3.2, -1.6, 0.0}) u.push_back({{4.8, y}, 1.0});
  std::vector<Disk> spurred = u;
  spurred.push_back({{1.3, -1.6}, 1.0});
  spurred.push_back({{2.6, -1.6}, 1.0});
  const Vec2 s(0.0, 0.5);
  const Vec2 t(4.8, 0.5);
  const PlanResult with_spur = solve(spurred, s, t);
  const PlanResult without = solve(u, s, t);
  ASSERT_TRUE(with_spur.feasible());
  ASSERT_TRUE(without.feasible());
  EXPECT_NEAR(with_spur.length, without.length, 1e-12 * without.length);
  // Round the hole, whose lowest point is the bottom lens's corner (2.4, -4.2).
  EXPECT_GT(with_spur.length, 2.0 * std::hypot(2.4, 4.7));
  GlobalOptions corners;
  corners.search = GlobalOptions::Search::Corners;
  QueryStats stats;
  EXPECT_NEAR(GlobalNetwork(spurred, {}, corners).query(s, t, &stats).length, without.length, 1e-12 * without.length);
  EXPECT_GT(stats.nodes_off_path, 0);
  QueryStats plain;
  (void)GlobalNetwork(u, {}, corners).query(s, t, &plain);
  EXPECT_EQ(plain.nodes_off_path, 0);  // no bridge off the path
}

TEST(GlobalNetwork, SingleDisk) {
  const PlanResult r = solve({{{0.0, 0.0}, 1.0}}, {-0.5, 0.0}, {0.0, 0.5});
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, std::hypot(0.5, 0.5), 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0}));
}

TEST(GlobalNetwork, InfeasibleStatuses) {
  const std::vector<Disk> disks{{{0.0, 0.0}, 1.0}, {{3.0, 0.0}, 1.0}};
  EXPECT_EQ(solve(disks, {5.0, 0.0}, {0.0, 0.0}).status, PlanStatus::StartUncovered);
  EXPECT_EQ(solve(disks, {0.0, 0.0}, {5.0, 0.0}).status, PlanStatus::GoalUncovered);
  EXPECT_EQ(solve(disks, {0.0, 0.0}, {3.0, 0.0}).status, PlanStatus::Disconnected);
  EXPECT_EQ(solve({}, {0.0, 0.0}, {0.0, 0.0}).status, PlanStatus::StartUncovered);
}

TEST(GlobalNetwork, DuplicateCentresAndCollinearSites) {
  const std::vector<Disk> disks{{{0.0, 0.0}, 1.0}, {{1.5, 0.0}, 1.0}, {{1.5, 0.0}, 1.0}, {{3.0, 0.0}, 1.0}};
  const PlanResult r = solve(disks, {-0.5, 0.0}, {3.5, 0.0});
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 4.0, 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1, 3}));
  // Off the axis the chain bends at the lens corners (0.75, +-sqrt(1 - 0.75^2)) ... on the
  // way from the bottom of disk 0 to the bottom of disk 3.
  const double h = std::sqrt(1.0 - 0.75 * 0.75);
  const PlanResult low = solve(disks, {0.0, -0.95}, {3.0, -0.95});
  ASSERT_TRUE(low.feasible());
  EXPECT_NEAR(low.length, 2.0 * std::hypot(0.75, 0.95 - h) + 1.5, 1e-12);
}

TEST(GlobalNetwork, ManyQueriesOnOneNetwork) {
  const GlobalNetwork net(std::vector<Disk>{{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}});
  EXPECT_NEAR(net.query({0.0, -0.9}, {1.6, -0.9}).length, 2.0 * std::sqrt(0.73), 1e-12);
  EXPECT_NEAR(net.query({0.0, 0.9}, {1.6, 0.9}).length, 2.0 * std::sqrt(0.73), 1e-12);
  EXPECT_NEAR(net.query({-0.5, 0.0}, {2.0, 0.0}).length, 2.5, 1e-12);
}

TEST(GlobalPlanner, RegisteredByName) {
  const auto planner = make_planner("global");
  EXPECT_EQ(planner->name(), "global");
  const Scenario sc = make_scenario({{0.0, 0.0}, {1.6, 0.0}}, 1.0, {0.0, -0.9}, {1.6, -0.9});
  const PlanResult r = planner->plan(sc);
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.method, "global");
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(0.73), 1e-12);
  EXPECT_NEAR(r.time, r.length / sc.uav.speed, 1e-12);
}

}  // namespace
}  // namespace cellfly::core::global
