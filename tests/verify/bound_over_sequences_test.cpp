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
  const core::Scenario sc =
      core::make_scenario({{-600, 0}, {0, 600}, {600, 0}, {0, -600}}, 500.0, {-600, 0}, {600, 0});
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
    const SequencesBound b = lower_bound_over_sequences(sc, {}, i % 2 == 0 ? std::vector<std::vector<int>>{opt.sequence}
                                                                          : std::vector<std::vector<int>>{});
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

}  // namespace
}  // namespace cellfly::verify
