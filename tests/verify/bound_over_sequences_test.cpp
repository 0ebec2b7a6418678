// verify::lower_bound_over_sequences against optima worked out by hand and by the exact
// `visibility` method.

#include "cellfly/verify/bound_over_sequences.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "support/hp_dual_bound.hpp"

namespace cellfly::verify {
namespace {

// Radius 5 at (0,0) and (8,0), start (0,-4.5), goal (8,-4.5): the shortest covered path bends
// at the lens corner (4,-3), 2 sqrt(16 + 2.25) long.
TEST(BoundOverSequences, TwoDisksBoundTheirOneCorner) {
  const core::Scenario sc = core::make_scenario({{0, 0}, {8, 0}}, 5.0, {0.0, -4.5}, {8.0, -4.5});
  const SequencesBound b = lower_bound_over_sequences(sc);
  ASSERT_TRUE(b.lower_bound.has_value()) << b.note;
  const double optimum = 2.0 * std::sqrt(18.25);
  EXPECT_LE(*b.lower_bound, optimum);
  EXPECT_GE(*b.lower_bound, optimum * (1.0 - 1e-12));
}

// A ring with a hole: four disks of radius 500 at (+-600, 0), (0, +-600) leave the centre
// uncovered, so the straight line from (-600, 0) to (600, 0) is not covered and the optimum
// (the exact visibility method) goes round, two ways of equal length by symmetry.
TEST(BoundOverSequences, RingWithAHoleIsBoundedByTheWayRound) {
  const core::Scenario sc = core::make_scenario({{-600, 0}, {0, 600}, {600, 0}, {0, -600}}, 500.0, {-600, 0}, {600, 0});
  core::visibility::VisibilityPlanner exact;
  const core::PlanResult opt = exact.plan(sc);
  ASSERT_TRUE(opt.feasible());
  const SequencesBound b = lower_bound_over_sequences(sc);
  ASSERT_TRUE(b.lower_bound.has_value()) << b.note;
  EXPECT_LE(*b.lower_bound, opt.length);
  EXPECT_GE(*b.lower_bound, opt.length * (1.0 - 1e-9));
  EXPECT_GT(opt.length, 1200.0);  // the straight line crosses the hole
}

// On seeded random instances within the budget: the bound never exceeds the exact optimum of
// the union (the visibility method) and closes on it to 1e-9 relative.
TEST(BoundOverSequences, BoundsTheUnionOptimumOnRandomInstances) {
  int bounded = 0;
  for (std::uint64_t i = 0; i < 24; ++i) {
    core::LayoutOptions o;
    o.stations = 12;
    o.width = 2200.0;  // dense enough that most instances are feasible
    o.height = 2200.0;
    const core::Scenario sc = core::generate_instance(o, core::instance_seed(20261220, i));
    core::visibility::VisibilityPlanner exact;
    const core::PlanResult opt = exact.plan(sc);
    if (!opt.feasible()) continue;
    // Half the instances seed the search with the optimum's own sequence: it prunes sooner,
    // and the bound must not change beyond the tolerance.
    const SequencesBound b = lower_bound_over_sequences(
        sc, {}, i % 2 == 0 ? std::vector<std::vector<int>>{opt.sequence} : std::vector<std::vector<int>>{});
    if (!b.lower_bound) continue;  // over the search budget
    ++bounded;
    EXPECT_LE(*b.lower_bound, opt.length * (1.0 + 1e-12)) << "instance " << i;
    EXPECT_GE(*b.lower_bound, opt.length * (1.0 - 1e-9)) << "instance " << i;
  }
  ::testing::Test::RecordProperty("bounded", bounded);
  EXPECT_GE(bounded, 10);
}

// One disk far from the origin holding start and goal: the optimum is the straight segment,
// whose length in 50 digits the bound may never exceed (the bound is evaluated on the problem
// as given, not on a translated copy of it, whose rounding could lift it by an ulp).
TEST(BoundOverSequences, NeverAboveTheStraightSegmentFarFromTheOrigin) {
  core::Rng rng(20261220);
  for (int i = 0; i < 200; ++i) {
    const double cx = 1e6 + rng.uniform(0.0, 1.0);
    const double cy = -3e6 + rng.uniform(0.0, 1.0);
    const core::Vec2 s{cx + rng.uniform(-300.0, 300.0), cy + rng.uniform(-300.0, 300.0)};
    const core::Vec2 t{cx + rng.uniform(-300.0, 300.0), cy + rng.uniform(-300.0, 300.0)};
    const core::Scenario sc = core::make_scenario({{cx, cy}}, 500.0, s, t);
    const SequencesBound b = lower_bound_over_sequences(sc);
    ASSERT_TRUE(b.lower_bound.has_value()) << b.note;
    using cellfly::testing::hp::Real;
    const Real dx = Real(t.x()) - Real(s.x());
    const Real dy = Real(t.y()) - Real(s.y());
    EXPECT_LE(Real(*b.lower_bound), boost::multiprecision::sqrt(dx * dx + dy * dy)) << "case " << i;
  }
}

// Disks 30 apart with radius 5 do not meet: no path, so no bound, and the note says why.
TEST(BoundOverSequences, DisconnectedCoverageHasNoBound) {
  const core::Scenario sc = core::make_scenario({{0, 0}, {30, 0}}, 5.0, {0, 0}, {30, 0});
  const SequencesBound b = lower_bound_over_sequences(sc);
  EXPECT_FALSE(b.lower_bound.has_value());
  EXPECT_EQ(b.note, "no association sequence joins the start to the goal");
}

TEST(BoundOverSequences, LargeNetworksAreNotSearched) {
  std::vector<core::Vec2> sites;
  for (int i = 0; i < 100; ++i) sites.push_back({400.0 * i, 0.0});
  const core::Scenario sc = core::make_scenario(sites, 500.0, {0, 0}, {39600, 0});
  const SequencesBound b = lower_bound_over_sequences(sc);
  EXPECT_FALSE(b.lower_bound.has_value());
  EXPECT_NE(b.note.find("32 stations"), std::string::npos) << b.note;
}

// s = (0,0), t = (10,0), reach 12: the ellipse has centre (5,0), semi-axes 6 and sqrt(11).
// Unit disk at (5,5): its nearest point (5,4) has 2 sqrt(41) = 12.81 > 12, out (the bound
// 2 sqrt(50) - 2 = 12.14 says so too). Unit disk at (5,4.3): (5,3.3) has 2 sqrt(35.89) = 11.98,
// in. Radius 5 at (30,0): 30 + 20 - 10 = 40, out. Radius 1 at (-1.5,0): it holds the start, in.
TEST(BoundOverSequences, StationsWithinReachOfTheEllipse) {
  core::Scenario sc;
  sc.start = {0.0, 0.0};
  sc.goal = {10.0, 0.0};
  sc.stations = {{"a", {5.0, 5.0}, 1.0}, {"b", {5.0, 4.3}, 1.0}, {"c", {30.0, 0.0}, 5.0}, {"d", {-1.5, 0.0}, 1.0}};
  EXPECT_EQ(stations_within_reach(sc, 12.0), (std::vector<int>{1, 3}));
  EXPECT_EQ(stations_within_reach(sc, 40.0), (std::vector<int>{0, 1, 2, 3}));  // 40 is not beyond 40
}

// 100 disks of radius 500 every 400 m along the x axis, start (0,0), goal (2000,0): the
// straight segment is covered, so the optimum is 2000 m. With that upper bound only the disks
// with x - 0 + x - 2000 - 1000 <= 2000, i.e. centres up to x = 2500 (7 of them), can carry a
// path that short, and the search over their sequences bounds the optimum.
TEST(BoundOverSequences, AnUpperBoundNarrowsALargeNetworkToTheReachableStations) {
  std::vector<core::Vec2> sites;
  for (int i = 0; i < 100; ++i) sites.push_back({400.0 * i, 0.0});
  const core::Scenario sc = core::make_scenario(sites, 500.0, {0, 0}, {2000, 0});
  EXPECT_FALSE(lower_bound_over_sequences(sc).lower_bound.has_value());  // 100 stations: not searched
  const SequencesBound b = lower_bound_over_sequences(sc, {}, {}, 2000.0);
  ASSERT_TRUE(b.lower_bound.has_value()) << b.note;
  EXPECT_EQ(b.stations, 7u);
  EXPECT_LE(*b.lower_bound, 2000.0);
  EXPECT_GE(*b.lower_bound, 2000.0 * (1.0 - 1e-12));
  // A mission along the whole line reaches every station: still too many, and the note says so.
  const core::Scenario far = core::make_scenario(sites, 500.0, {0, 0}, {39600, 0});
  const SequencesBound none = lower_bound_over_sequences(far, {}, {}, 39600.0);
  EXPECT_FALSE(none.lower_bound.has_value());
  EXPECT_NE(none.note.find("within reach of a path as short as the upper bound (100)"), std::string::npos) << none.note;
}

// Seeded networks of 60 stations, over the 32-station limit: with an upper bound a little above
// the exact optimum (the visibility method's length plus 1e-6 relative, above its slack), the
// bound over the reachable stations still never exceeds the optimum and closes on it.
TEST(BoundOverSequences, NarrowedSearchBoundsTheUnionOptimumOnRandomInstances) {
  int bounded = 0;
  int bent = 0;
  for (std::uint64_t i = 0; i < 30; ++i) {
    core::LayoutOptions o;
    o.stations = 60;
    o.width = 4000.0;
    o.height = 4000.0;
    core::Scenario sc = core::generate_instance(o, core::instance_seed(20261221, i));
    // A short mission in the middle, so that few stations are within reach.
    sc.start = {1200.0, 2000.0};
    sc.goal = {2800.0, 2000.0};
    core::visibility::VisibilityPlanner exact;
    const core::PlanResult opt = exact.plan(sc);
    if (!opt.feasible()) continue;
    const SequencesBound b = lower_bound_over_sequences(sc, {}, {opt.sequence}, opt.length * (1.0 + 1e-6));
    if (!b.lower_bound) continue;  // over the budget
    ++bounded;
    bent += opt.length > 1600.0 * (1.0 + 1e-9) ? 1 : 0;
    EXPECT_LT(b.stations, sc.stations.size()) << "instance " << i;
    EXPECT_LE(*b.lower_bound, opt.length * (1.0 + 1e-12)) << "instance " << i;
    EXPECT_GE(*b.lower_bound, opt.length * (1.0 - 1e-9)) << "instance " << i;
  }
  ::testing::Test::RecordProperty("bounded", bounded);
  ::testing::Test::RecordProperty("bent", bent);
  EXPECT_GE(bounded, 10);
  EXPECT_GE(bent, 3);  // not only straight segments
}

}  // namespace
}  // namespace cellfly::verify
