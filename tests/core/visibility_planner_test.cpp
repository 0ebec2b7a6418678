#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"

namespace cellfly::core::visibility {
namespace {

Scenario with_radii(const std::vector<Vec2>& centres, const std::vector<double>& radii, Vec2 s, Vec2 t) {
  Scenario sc = make_scenario(centres, 1.0, s, t);
  for (std::size_t i = 0; i < radii.size(); ++i) sc.stations[i].radius = radii[i];
  return sc;
}

void expect_point(const Vec2& p, double x, double y, double tol = 1e-9) {
  EXPECT_NEAR(p.x(), x, tol);
  EXPECT_NEAR(p.y(), y, tol);
}

TEST(VisibilityPlanner, StraightThroughTwoDisks) {
  VisibilityPlanner planner;
  const PlanResult r = planner.plan(make_scenario({{0.0, 0.0}, {1.5, 0.0}}, 1.0, {-0.5, 0.0}, {2.0, 0.0}));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.5, 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1}));
  ASSERT_EQ(r.handovers.size(), 1u);
  // Equal radii: the handover is on the bisector x = 0.75.
  expect_point(r.handovers[0].point, 0.75, 0.0);
  EXPECT_EQ(r.handovers[0].kind, HandoverKind::NonTurning);
  EXPECT_EQ(r.method, "visibility");
}

TEST(VisibilityPlanner, TurnsAtTheLensCornerBelowTheWaist) {
  VisibilityPlanner planner;
  const PlanResult r = planner.plan(make_scenario({{0.0, 0.0}, {1.6, 0.0}}, 1.0, {0.0, -0.9}, {1.6, -0.9}));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(0.73), 1e-12);
  ASSERT_EQ(r.waypoints.size(), 3u);
  expect_point(r.waypoints[1], 0.8, -0.6);
  EXPECT_EQ(r.handovers[0].kind, HandoverKind::Turning);
}

// Eight unit disks on a circle of radius 2 around a hole. From the centre of the left disk to
// that of the right one the path goes around the hole through the inner corners at 112.5 and
// 67.5 degrees (radius rho = 2 cos(pi/8) - sqrt(1 - 4 sin^2(pi/8))): the segment from the
// start to the 112.5-degree corner passes outside the 157.5-degree one, and the path turns
// the same way at both corners.
TEST(VisibilityPlanner, GoesAroundAHole) {
  std::vector<Vec2> centres;
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4.0;
    centres.emplace_back(2.0 * std::cos(a), 2.0 * std::sin(a));
  }
  VisibilityPlanner planner;
  const PlanResult r = planner.plan(make_scenario(centres, 1.0, {-2.0, 0.0}, {2.0, 0.0}));
  ASSERT_TRUE(r.feasible());
  const double s8 = std::sin(std::numbers::pi / 8.0);
  const double rho = 2.0 * std::cos(std::numbers::pi / 8.0) - std::sqrt(1.0 - 4.0 * s8 * s8);
  const Vec2 v2(rho * std::cos(5.0 * std::numbers::pi / 8.0), rho * std::sin(5.0 * std::numbers::pi / 8.0));
  const Vec2 v3(-v2.x(), v2.y());
  const double expected = 2.0 * (v2 - Vec2(-2.0, 0.0)).norm() + (v3 - v2).norm();
  EXPECT_NEAR(r.length, expected, 1e-9);
  // Above or below the hole (mirror images); the turning handovers are those two corners.
  const double side = r.waypoints[r.waypoints.size() / 2].y() > 0.0 ? 1.0 : -1.0;
  int turning = 0;
  for (const Handover& h : r.handovers) {
    if (h.kind != HandoverKind::Turning) continue;
    ++turning;
    EXPECT_NEAR(std::abs(h.point.x()), v3.x(), 1e-9);
    EXPECT_NEAR(h.point.y(), side * v3.y(), 1e-9);
  }
  EXPECT_EQ(turning, 2);
}

// L-shaped corridor g1 (0,0), g2 (1.6,0), g3 (1.6,1.6): the path turns at the lens corners
// (0.8, 0.6) and (1.0, 0.8) (hand derivation in alternating_iteration_test.cpp); the union
// has no other route.
TEST(VisibilityPlanner, CorridorOfLensCorners) {
  VisibilityPlanner planner;
  const PlanResult r = planner.plan(make_scenario({{0.0, 0.0}, {1.6, 0.0}, {1.6, 1.6}}, 1.0, {-0.9, 0.0}, {1.6, 2.5}));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(3.25) + std::sqrt(0.08), 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(r.waypoints.size(), 4u);
  expect_point(r.waypoints[1], 0.8, 0.6);
  expect_point(r.waypoints[2], 1.0, 0.8);
}

// Big disk A (0,0) R=2 with a small disk B (1,0) r=0.5 inside it, and C (3.2,0) r=1.5. The
// straight line is covered. With power distances B is never the serving station (its
// radical axis with A, x = 2.375, is outside B) and the A-C handover is on their radical
// axis |x|^2 - 4 = |x - 3.2|^2 - 2.25, x = 11.99 / 6.4.
TEST(VisibilityPlanner, UnequalRadiiWithANestedDisk) {
  VisibilityPlanner planner;
  const PlanResult r =
      planner.plan(with_radii({{0.0, 0.0}, {1.0, 0.0}, {3.2, 0.0}}, {2.0, 0.5, 1.5}, {-1.0, 0.0}, {4.0, 0.0}));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 5.0, 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 2}));
  ASSERT_EQ(r.handovers.size(), 1u);
  expect_point(r.handovers[0].point, 11.99 / 6.4, 0.0);
}

// Unequal radii A (0,0) r=1, C (1.5,0) r=0.8 cross at x = (2.25 + 1 - 0.64) / 3 = 0.87,
// y = -sqrt(1 - 0.87^2). The straight line from (0,-0.9) to (1.5,-0.7) leaves the union
// there, so the path turns at that corner; the nested disk (0.3,0) r=0.3 changes nothing.
TEST(VisibilityPlanner, UnequalRadiiTurnAtCorner) {
  VisibilityPlanner planner;
  const PlanResult r =
      planner.plan(with_radii({{0.0, 0.0}, {0.3, 0.0}, {1.5, 0.0}}, {1.0, 0.3, 0.8}, {0.0, -0.9}, {1.5, -0.7}));
  ASSERT_TRUE(r.feasible());
  const Vec2 c(0.87, -std::sqrt(1.0 - 0.87 * 0.87));
  EXPECT_NEAR(r.length, (c - Vec2(0.0, -0.9)).norm() + (Vec2(1.5, -0.7) - c).norm(), 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 2}));
  ASSERT_EQ(r.handovers.size(), 1u);
  expect_point(r.handovers[0].point, c.x(), c.y());
  EXPECT_EQ(r.handovers[0].kind, HandoverKind::Turning);
}

// Tangent unit disks at (0,0) and (2,0): the only way across is the touching point (1,0).
TEST(VisibilityPlanner, TangentDisksPassThroughTheTouchingPoint) {
  VisibilityPlanner planner;
  const PlanResult r = planner.plan(make_scenario({{0.0, 0.0}, {2.0, 0.0}}, 1.0, {-0.5, 0.3}, {2.5, -0.3}));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(2.34), 1e-9);
  ASSERT_EQ(r.handovers.size(), 1u);
  expect_point(r.handovers[0].point, 1.0, 0.0, 1e-8);
}

// 1e-10 apart: tangent within tolerance, connected as in the association graph.
TEST(VisibilityPlanner, NearlyTangentDisksConnect) {
  VisibilityPlanner planner;
  const PlanResult r = planner.plan(make_scenario({{0.0, 0.0}, {2.0 + 1e-10, 0.0}}, 1.0, {-0.5, 0.3}, {2.5, -0.3}));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(2.34), 1e-8);
}

TEST(VisibilityPlanner, StartAndGoalOnBoundaries) {
  VisibilityPlanner planner;
  // On the outer circles, straight across.
  const PlanResult a = planner.plan(make_scenario({{0.0, 0.0}, {1.5, 0.0}}, 1.0, {-1.0, 0.0}, {2.5, 0.0}));
  ASSERT_TRUE(a.feasible());
  EXPECT_NEAR(a.length, 3.5, 1e-12);
  // Start at the union corner (0.75, sqrt(1 - 0.75^2)), goal on the far side of disk 2.
  const Vec2 corner(0.75, std::sqrt(1.0 - 0.5625));
  const PlanResult b = planner.plan(make_scenario({{0.0, 0.0}, {1.5, 0.0}}, 1.0, corner, {2.5, 0.0}));
  ASSERT_TRUE(b.feasible());
  EXPECT_NEAR(b.length, (Vec2(2.5, 0.0) - corner).norm(), 1e-12);
}

TEST(VisibilityPlanner, StartEqualsGoal) {
  VisibilityPlanner planner;
  const PlanResult r = planner.plan(make_scenario({{0.0, 0.0}, {1.5, 0.0}}, 1.0, {1.2, 0.1}, {1.2, 0.1}));
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.length, 0.0);
  EXPECT_EQ(r.sequence, (std::vector<int>{1}));  // nearest to (1.2, 0.1)
  EXPECT_EQ(r.waypoints.size(), 2u);
  EXPECT_TRUE(r.handovers.empty());
}

TEST(VisibilityPlanner, InfeasibleCases) {
  VisibilityPlanner planner;
  EXPECT_EQ(planner.plan(make_scenario({{0.0, 0.0}}, 1.0, {3.0, 0.0}, {0.0, 0.0})).status, PlanStatus::StartUncovered);
  EXPECT_EQ(planner.plan(make_scenario({{0.0, 0.0}}, 1.0, {0.0, 0.0}, {3.0, 0.0})).status, PlanStatus::GoalUncovered);
  const PlanResult d = planner.plan(make_scenario({{0.0, 0.0}, {2.1, 0.0}}, 1.0, {0.0, 0.0}, {2.1, 0.0}));
  EXPECT_EQ(d.status, PlanStatus::Disconnected);
  EXPECT_FALSE(d.feasible());
  EXPECT_TRUE(d.waypoints.empty());
}

// The goal heuristic and the tangent pruning only skip work: plain Dijkstra on every edge
// gives the same length.
TEST(VisibilityPlanner, SearchVariantsAgree) {
  int feasible = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    LayoutOptions o;
    o.layout = seed % 2 ? Layout::Uniform : Layout::Hex;
    o.stations = 10 + seed % 30;
    const Scenario sc = generate_instance(o, seed);
    VisibilityPlanner fast;
    const PlanResult reference = fast.plan(sc);
    for (int variant = 0; variant < 3; ++variant) {
      VisibilityPlanner other({.goal_heuristic = variant != 0, .tangent_pruning = variant == 0});
      const PlanResult r = other.plan(sc);
      ASSERT_EQ(r.status, reference.status) << sc.name;
      if (r.feasible()) {
        EXPECT_NEAR(r.length, reference.length, 1e-9 * reference.length) << sc.name;
      }
    }
    feasible += reference.feasible() ? 1 : 0;
  }
  EXPECT_GT(feasible, 10);
}

// The answer is in association form: leg n inside disk b_n, served by the station of least
// power distance along it, simple sequence, handovers between consecutive stations.
TEST(VisibilityPlanner, AnswerIsTheNearestStationAssociation) {
  int checked = 0;
  for (std::uint64_t seed = 100; seed < 140; ++seed) {
    LayoutOptions o;
    o.layout = seed % 2 ? Layout::Uniform : Layout::Hex;
    o.stations = 20 + seed % 40;
    Scenario sc = generate_instance(o, seed);
    if (seed % 3 == 0) {
      for (std::size_t i = 0; i < sc.stations.size(); ++i)
        sc.stations[i].radius *= 0.8 + 0.05 * static_cast<double>(i % 9);
    }
    VisibilityPlanner planner;
    const PlanResult r = planner.plan(sc);
    if (!r.feasible()) continue;
    ++checked;
    ASSERT_EQ(r.waypoints.size(), r.sequence.size() + 1) << sc.name;
    ASSERT_EQ(r.handovers.size() + 1, r.sequence.size()) << sc.name;
    std::vector<int> sorted = r.sequence;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << sc.name;
    double length = 0.0;
    for (std::size_t n = 0; n < r.sequence.size(); ++n) {
      const Disk d = sc.disk(static_cast<std::size_t>(r.sequence[n]));
      const Vec2& a = r.waypoints[n];
      const Vec2& b = r.waypoints[n + 1];
      EXPECT_TRUE(d.contains(a) && d.contains(b)) << sc.name << " leg " << n;
      length += (b - a).norm();
      const Vec2 mid = 0.5 * (a + b);
      auto power = [&](std::size_t k) {
        return (mid - sc.stations[k].position).squaredNorm() - sc.stations[k].radius * sc.stations[k].radius;
      };
      double least = power(static_cast<std::size_t>(r.sequence[n]));
      for (std::size_t k = 0; k < sc.stations.size(); ++k) least = std::min(least, power(k));
      EXPECT_LE(power(static_cast<std::size_t>(r.sequence[n])), least + 1e-6) << sc.name << " leg " << n;
      if (n > 0) {
        EXPECT_EQ(r.handovers[n - 1].from, r.sequence[n - 1]);
        EXPECT_EQ(r.handovers[n - 1].to, r.sequence[n]);
      }
    }
    EXPECT_NEAR(r.length, length, 1e-9 * length);
  }
  EXPECT_GT(checked, 15);
}

}  // namespace
}  // namespace cellfly::core::visibility
