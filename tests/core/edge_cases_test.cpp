#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "support/plan_invariants.hpp"

// Degenerate scenarios through the paper planner, each against a hand-computed answer.
// docs/numerics.md says which way each decision within tolerance goes.

namespace cellfly::core::paper {
namespace {

using cellfly::testing::plan_violation;

PlanResult plan(const Scenario& sc, bool bound = true) {
  SequenceSearchOptions o;
  o.branch_and_bound = bound;
  PaperPlanner planner(o);
  PlanResult r = planner.plan(sc);
  EXPECT_EQ(plan_violation(sc, r), "");
  return r;
}

Scenario translated(Scenario sc, const Vec2& by, double scale = 1.0) {
  for (Station& s : sc.stations) {
    s.position = s.position * scale + by;
    s.radius *= scale;
  }
  sc.start = sc.start * scale + by;
  sc.goal = sc.goal * scale + by;
  return sc;
}

// Unit disks at x = 0, 2, 4 touch at (1, 0) and (3, 0): each handover region is one point.
// From (0, 0.5) to (4, 0.5) the path must pass both: 2 sqrt(1 + 0.25) + 2.
TEST(EdgeCases, TangentChainPassesTheTouchingPoints) {
  const Scenario sc = make_scenario({{0, 0}, {2, 0}, {4, 0}}, 1.0, {0, 0.5}, {4, 0.5});
  for (bool bound : {true, false}) {
    const PlanResult r = plan(sc, bound);
    ASSERT_TRUE(r.feasible());
    EXPECT_NEAR(r.length, 2.0 * std::sqrt(1.25) + 2.0, 1e-9);
    ASSERT_EQ(r.sequence, (std::vector<int>{0, 1, 2}));
    EXPECT_NEAR((r.waypoints[1] - Vec2(1, 0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((r.waypoints[2] - Vec2(3, 0)).norm(), 0.0, 1e-9);
    EXPECT_EQ(r.handovers[0].kind, HandoverKind::Turning);
  }
}

TEST(EdgeCases, TangentChainOnTheAxisIsStraight) {
  const PlanResult r = plan(make_scenario({{0, 0}, {2, 0}, {4, 0}}, 1.0, {-0.5, 0}, {4.5, 0}));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 5.0, 1e-12);
  for (const Handover& h : r.handovers) EXPECT_EQ(h.kind, HandoverKind::NonTurning);
}

// A gap of 1e-6 m between the circles is far beyond the 4e-9 m tolerance: disconnected.
TEST(EdgeCases, AlmostTangentGapIsDisconnected) {
  const PlanResult r = plan(make_scenario({{0, 0}, {2 + 1e-6, 0}}, 1.0, {0, 0}, {2, 0}));
  EXPECT_EQ(r.status, PlanStatus::Disconnected);
}

// Two stations at the same place with the same radius, then a third: the optimum is the
// straight line, whichever of the twins is used.
TEST(EdgeCases, CoincidentStations) {
  const Scenario sc = make_scenario({{0, 0}, {0, 0}, {1.5, 0}}, 1.0, {-0.5, 0}, {2.0, 0});
  for (bool bound : {true, false}) {
    const PlanResult r = plan(sc, bound);
    ASSERT_TRUE(r.feasible());
    EXPECT_NEAR(r.length, 2.5, 1e-12);
    EXPECT_EQ(r.sequence.back(), 2);
  }
  // Start and goal both inside the twins only.
  const PlanResult inside = plan(make_scenario({{0, 0}, {0, 0}}, 1.0, {-0.5, 0}, {0.5, 0.5}));
  ASSERT_TRUE(inside.feasible());
  EXPECT_NEAR(inside.length, std::hypot(1.0, 0.5), 1e-12);
}

TEST(EdgeCases, StartAndGoalExactlyOnTheCoverageBoundary) {
  // (-1, 0) and (2.5, 0) lie on the outer circles: straight line of length 3.5.
  const PlanResult r = plan(make_scenario({{0, 0}, {1.5, 0}}, 1.0, {-1, 0}, {2.5, 0}));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 3.5, 1e-12);
  // A boundary point that is not representable exactly is still covered.
  const Vec2 s(std::cos(2.0), std::sin(2.0));
  const PlanResult on_arc = plan(make_scenario({{0, 0}, {1.5, 0}}, 1.0, s, {2.5, 0}));
  ASSERT_TRUE(on_arc.feasible());
  // Beyond the slack (2e-9 m for R = 1) the point is uncovered.
  EXPECT_EQ(plan(make_scenario({{0, 0}, {1.5, 0}}, 1.0, {-1 - 1e-8, 0}, {2.5, 0})).status, PlanStatus::StartUncovered);
  EXPECT_EQ(plan(make_scenario({{0, 0}, {1.5, 0}}, 1.0, {-1, 0}, {2.5 + 1e-8, 0})).status, PlanStatus::GoalUncovered);
}

TEST(EdgeCases, StartEqualsGoal) {
  const Scenario one = make_scenario({{0, 0}, {1.5, 0}}, 1.0, {-0.5, 0.2}, {-0.5, 0.2});
  const PlanResult r = plan(one);
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.length, 0.0);
  EXPECT_EQ(r.sequence.size(), 1u);
  // In the handover region of two stations, and at the touching point of tangent disks.
  const PlanResult lens = plan(make_scenario({{0, 0}, {1.5, 0}}, 1.0, {0.75, 0}, {0.75, 0}));
  ASSERT_TRUE(lens.feasible());
  EXPECT_EQ(lens.length, 0.0);
  const PlanResult touch = plan(make_scenario({{0, 0}, {2, 0}}, 1.0, {1, 0}, {1, 0}));
  ASSERT_TRUE(touch.feasible());
  EXPECT_EQ(touch.length, 0.0);
  // Outside every disk: uncovered, not a zero-length plan.
  EXPECT_EQ(plan(make_scenario({{0, 0}}, 1.0, {5, 5}, {5, 5})).status, PlanStatus::StartUncovered);
  // The iteration itself on a two-disk sequence with start == goal in the lens.
  const SequenceProblem p{{0.75, 0}, {0.75, 0}, {{{0, 0}, 1}, {{1.5, 0}, 1}}};
  const AlternatingResult a = alternate_handovers(p);
  EXPECT_NEAR(a.length, 0.0, 1e-12);
  EXPECT_TRUE(a.converged);
}

TEST(EdgeCases, CollinearChainIsStraight) {
  std::vector<Vec2> centres;
  for (int i = 0; i < 5; ++i) centres.emplace_back(1.5 * i, 0.0);
  const Scenario sc = make_scenario(centres, 1.0, {-0.9, 0}, {6.9, 0});
  for (bool bound : {true, false}) {
    const PlanResult r = plan(sc, bound);
    ASSERT_TRUE(r.feasible());
    EXPECT_NEAR(r.length, 7.8, 1e-12);
    EXPECT_EQ(r.sequence, (std::vector<int>{0, 1, 2, 3, 4}));
    for (const Handover& h : r.handovers) EXPECT_EQ(h.kind, HandoverKind::NonTurning);
  }
  // Collinear along a diagonal: the same chain rotated by 45 degrees.
  std::vector<Vec2> diag;
  const Vec2 u = Vec2(1, 1).normalized();
  for (const Vec2& c : centres) diag.push_back(c.x() * u);
  const PlanResult d = plan(make_scenario(diag, 1.0, -0.9 * u, 6.9 * u));
  ASSERT_TRUE(d.feasible());
  EXPECT_NEAR(d.length, 7.8, 1e-12);
}

// Radius-20 disks around (1e6, 1e6): the tangent chain scaled by 20.
TEST(EdgeCases, FarFromTheOriginWithSmallRadii) {
  const Scenario base = make_scenario({{0, 0}, {2, 0}, {4, 0}}, 1.0, {0, 0.5}, {4, 0.5});
  const PlanResult r = plan(translated(base, {1e6, 1e6}, 20.0));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 20.0 * (2.0 * std::sqrt(1.25) + 2.0), 1e-7);
  // The L chain of alternating_iteration_test (corners c12 = (0.8, 0.6), c23 = (1.0, 0.8)).
  const Scenario l = make_scenario({{0, 0}, {1.6, 0}, {1.6, 1.6}}, 1.0, {-0.9, 0}, {1.6, 2.5});
  const PlanResult lr = plan(translated(l, {-1e6, 1e6}, 30.0));
  ASSERT_TRUE(lr.feasible());
  EXPECT_NEAR(lr.length, 30.0 * (2.0 * std::sqrt(3.25) + std::sqrt(0.08)), 1e-7);
}

// A random instance shrunk to radius 20 m or 1 mm and moved to (1e6, -1e6) keeps its answer
// (to the input's rounding: ulp(1e6) / 1 mm = 1.2e-7 relative) and its invariants. With 1 mm
// radii, seed 27 came out 0.11% long before the planner moved to start-relative coordinates:
// the dual bound's rounding at |x| = 1e6 exceeded the pruning margin.
TEST(EdgeCases, TranslationToAMillionMetresKeepsTheAnswer) {
  LayoutOptions o;
  o.stations = 10;
  for (const double radius : {20.0, 1e-3}) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const Scenario sc = generate_instance(o, seed);
      const PlanResult near = plan(sc);
      const double scale = radius / o.radius;
      const PlanResult far = plan(translated(sc, {1e6, -1e6}, scale));
      ASSERT_EQ(near.status, far.status) << "seed " << seed;
      if (!near.feasible()) continue;
      EXPECT_NEAR(far.length / scale, near.length, 1e-6 * near.length) << "seed " << seed << " radius " << radius;
    }
  }
}

// A disk inside another: big (0,0) R 10 holds small (3,0) R 1. The union is the big disk.
TEST(EdgeCases, DiskInsideAnother) {
  Scenario sc = make_scenario({{0, 0}, {3, 0}}, 1.0, {3.5, 0}, {-5, 0});
  sc.stations[0].radius = 10.0;
  const PlanResult r = plan(sc);
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 8.5, 1e-12);
  // Internally tangent small disk (1,0) R 1 in (0,0) R 2, and a third disk (3,0) R 1.2
  // reaching into both: from (1.5,0) to (4,0) straight, 2.5.
  Scenario t = make_scenario({{0, 0}, {1, 0}, {3, 0}}, 1.0, {1.5, 0}, {4, 0});
  t.stations[0].radius = 2.0;
  t.stations[2].radius = 1.2;
  for (bool bound : {true, false}) {
    const PlanResult tr = plan(t, bound);
    ASSERT_TRUE(tr.feasible());
    EXPECT_NEAR(tr.length, 2.5, 1e-12);
  }
  // The goal only in the small disk, the start only in the big one beyond it.
  Scenario g = make_scenario({{0, 0}, {6, 0}}, 1.0, {-9, 0}, {6.5, 0.5});
  g.stations[0].radius = 10.0;
  const PlanResult gr = plan(g);
  ASSERT_TRUE(gr.feasible());
  EXPECT_NEAR(gr.length, std::hypot(15.5, 0.5), 1e-12);
}

}  // namespace
}  // namespace cellfly::core::paper

namespace cellfly::core {
namespace {

// Opposite corners of the loader's range with the smallest radius: the overlap grid has
// 1e12 cells per axis, and its hash must not overflow (a finding of the UBSan build).
TEST(EdgeCases, GridAtTheCoordinateLimits) {
  const Scenario sc =
      make_scenario({{1e9, 1e9}, {-1e9, -1e9}, {1e9, 1e9 - 1.5e-3}}, 1e-3, {1e9, 1e9}, {1e9, 1e9 - 2e-3});
  const AssociationGraph g(sc);
  EXPECT_EQ(g.neighbours(0), (std::vector<int>{2}));
  EXPECT_TRUE(g.neighbours(1).empty());
  EXPECT_EQ(g.feasibility(), PlanStatus::Planned);
}

}  // namespace
}  // namespace cellfly::core
