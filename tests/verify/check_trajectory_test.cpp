// verify::check_trajectory on paths whose answers are worked out by hand (or by another method).

#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/core/global/global_planner.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/geometry/exact_coverage.hpp"
#include "cellfly/verify/check_trajectory.hpp"

namespace cellfly::verify {
namespace {

using core::make_scenario;

// Three stations of radius 500 at A (0, 0), C (700, 700), B (1400, 0): A-C and C-B overlap
// (990 < 1000 m), A-B do not (1400 m). The straight line y = 0 is covered by A for x <= 500 and
// by B for x >= 900, never by C (700 > 500): the uncovered stretch is (500, 900), 400 m. Its
// point (x, 0) is x - 500 from A, 900 - x from B and sqrt((x - 700)^2 + 700^2) - 500 >= 200 from
// C, so the largest distance from the coverage is 200 m, at x = 700.
core::Scenario detour_scenario() { return make_scenario({{0, 0}, {700, 700}, {1400, 0}}, 500.0, {0, 0}, {1400, 0}); }

TEST(CheckTrajectory, StraightLineLeavingTheCoverage) {
  const core::Scenario sc = detour_scenario();
  const TrajectoryCheck c = check_trajectory(sc, {{{0, 0}, {1400, 0}}, {}, {}});
  EXPECT_FALSE(c.feasible);
  ASSERT_EQ(c.uncovered.size(), 1u);
  EXPECT_NEAR(c.uncovered[0].from.x(), 500.0, 1e-9);
  EXPECT_NEAR(c.uncovered[0].to.x(), 900.0, 1e-9);
  EXPECT_NEAR(c.uncovered[0].length, 400.0, 1e-9);
  EXPECT_NEAR(c.uncovered_length, 400.0, 1e-9);
  ASSERT_TRUE(c.first_uncovered.has_value());
  EXPECT_NEAR(c.first_uncovered->x(), 500.0, 1e-9);
  EXPECT_NEAR(c.first_uncovered->y(), 0.0, 1e-9);
  // Just past it the path is outside every disk.
  for (const core::Disk& d : sc.disks()) EXPECT_FALSE(geometry::in_closed_disk_exactly({500.001, 0.0}, d));
  EXPECT_GE(c.max_violation_m, 200.0);
  EXPECT_LE(c.max_violation_m, 200.0 + 400.0 / 64.0 + 1e-9);
  EXPECT_NEAR(c.min_margin_m, -200.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.length, 1400.0);
  EXPECT_LE(c.length_bounds[0], 1400.0);
  EXPECT_GE(c.length_bounds[1], 1400.0);
  // Served by A, then nobody, then B.
  ASSERT_EQ(c.legs.size(), 3u);
  EXPECT_EQ(c.legs[0].station, 0);
  EXPECT_EQ(c.legs[1].station, -1);
  EXPECT_EQ(c.legs[2].station, 2);
  EXPECT_NEAR(c.legs[0].length, 500.0, 1e-9);
  EXPECT_TRUE(c.handovers.empty());
  // The optimum goes round through C, by the lens corners (400, 300) and (1000, 300) (each on
  // two circles: 400^2 + 300^2 = 300^2 + 400^2 = 500^2): 500 + 600 + 500 = 1600 m, proved by the
  // search over sequences.
  ASSERT_TRUE(c.optimum.has_value());
  EXPECT_NEAR(c.optimum->length, 1600.0, 1e-9);
  ASSERT_TRUE(c.optimum->lower_bound.has_value()) << c.optimum->lower_bound_note;
  EXPECT_LE(*c.optimum->lower_bound, 1600.0);
  EXPECT_GE(*c.optimum->lower_bound, 1600.0 * (1.0 - 1e-9));
  EXPECT_TRUE(c.optimum->proved);
  ASSERT_TRUE(c.gap.has_value());
  EXPECT_LT(*c.gap, 0.0);
  EXPECT_TRUE(c.warnings.empty());
}

// Stations 800 m apart on a line, radius 500: the path through the centres is covered; with
// equal radii the serving station changes on the bisectors x = 400, 1200, where the margin is
// 500 - 400 = 100 m; the optimum is the same straight line, 1600 m.
TEST(CheckTrajectory, ChainThroughTheCentres) {
  const core::Scenario sc = make_scenario({{0, 0}, {800, 0}, {1600, 0}}, 500.0, {0, 0}, {1600, 0});
  const TrajectoryCheck c = check_trajectory(sc, {{{0, 0}, {800, 0}, {1600, 0}}, {}, {}});
  EXPECT_TRUE(c.feasible);
  EXPECT_TRUE(c.uncovered.empty());
  EXPECT_FALSE(c.first_uncovered.has_value());
  EXPECT_EQ(c.max_violation_m, 0.0);
  EXPECT_NEAR(c.min_margin_m, 100.0, 1e-9);
  ASSERT_EQ(c.legs.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(c.legs[static_cast<std::size_t>(k)].station, k);
  ASSERT_EQ(c.handovers.size(), 2u);
  EXPECT_NEAR(c.handovers[0].point.x(), 400.0, 1e-9);
  EXPECT_NEAR(c.handovers[1].point.x(), 1200.0, 1e-9);
  ASSERT_TRUE(c.optimum.has_value());
  EXPECT_NEAR(c.optimum->length, 1600.0, 1e-9);
  ASSERT_TRUE(c.gap.has_value());
  EXPECT_NEAR(*c.gap, 0.0, 1e-12);
}

// The `global` optimum's own path is feasible and has no gap (on the bundled hole map, where the
// straight line is not covered and the optimum bends round the hole).
TEST(CheckTrajectory, TheOptimumsOwnPath) {
  const core::Scenario sc = core::load_scenario(std::string(CELLFLY_SOURCE_DIR) + "/examples/scenarios/hole.json");
  core::global::GlobalPlanner planner;
  const core::PlanResult opt = planner.plan(sc);
  ASSERT_TRUE(opt.feasible());
  Trajectory t;
  t.waypoints = opt.waypoints;
  t.sequence = opt.sequence;
  const TrajectoryCheck c = check_trajectory(sc, t);
  EXPECT_TRUE(c.feasible) << "max violation " << c.max_violation_m;
  ASSERT_TRUE(c.gap.has_value());
  EXPECT_LT(std::abs(*c.gap), 1e-9);
  ASSERT_TRUE(c.sequence_optimum.has_value());
  EXPECT_NEAR(c.sequence_optimum->length, opt.length, 1e-6 * opt.length);
  // Eight stations: the search over sequences bounds every covered path, and the bracket
  // closes on global's own path.
  ASSERT_TRUE(c.optimum.has_value());
  ASSERT_TRUE(c.optimum->lower_bound.has_value()) << c.optimum->lower_bound_note;
  EXPECT_LE(*c.optimum->lower_bound, opt.length);
  EXPECT_GE(c.optimum->upper_bound, opt.length);
  EXPECT_TRUE(c.optimum->feasible);
  EXPECT_TRUE(c.optimum->proved);
}

// Two stations of radius 500 at (0, 0) and (800, 0), start (-300, 0), goal (1100, 0): the path
// through the lens corner (400, 300) (on both circles: 400^2 + 300^2 = 500^2) is feasible for the
// sequence (A, B) but 2 sqrt(700^2 + 300^2) long, while the optimum for that sequence is the
// straight line, 1400 m.
TEST(CheckTrajectory, SuboptimalHandoverForTheUsersSequence) {
  const core::Scenario sc = make_scenario({{0, 0}, {800, 0}}, 500.0, {-300, 0}, {1100, 0});
  const TrajectoryCheck c = check_trajectory(sc, {{{-300, 0}, {400, 300}, {1100, 0}}, {0, 1}, {}});
  EXPECT_TRUE(c.feasible);
  EXPECT_NEAR(c.length, 2.0 * std::sqrt(700.0 * 700.0 + 300.0 * 300.0), 1e-9);
  ASSERT_TRUE(c.sequence_optimum.has_value());
  EXPECT_NEAR(c.sequence_optimum->length, 1400.0, 1e-6);
  EXPECT_LT(c.sequence_optimum->length, c.length);
  EXPECT_LE(c.sequence_optimum->lower_bound, 1400.0 + 1e-9);
  EXPECT_GE(c.sequence_optimum->lower_bound, 1400.0 - 1e-6);
  EXPECT_TRUE(c.sequence_optimum->certified);
  ASSERT_TRUE(c.gap.has_value());
  EXPECT_NEAR(*c.gap, c.length / 1400.0 - 1.0, 1e-9);
  EXPECT_TRUE(c.warnings.empty());
}

TEST(CheckTrajectory, WarningsForOtherEndPointsAndFastTimes) {
  const core::Scenario sc = make_scenario({{0, 0}, {800, 0}}, 500.0, {-300, 0}, {1100, 0});
  // 1000 m in 10 s is 100 m/s, above the default max_speed of 70 m/s.
  const TrajectoryCheck c = check_trajectory(sc, {{{0, 0}, {1000, 0}}, {}, {0.0, 10.0}});
  EXPECT_TRUE(c.feasible);
  EXPECT_EQ(c.warnings.size(), 3u);
  ASSERT_TRUE(c.max_speed.has_value());
  EXPECT_DOUBLE_EQ(*c.max_speed, 100.0);
  ASSERT_TRUE(c.optimum.has_value());
  EXPECT_NEAR(c.optimum->length, 1000.0, 1e-9);  // between the path's own ends
}

// A 20 km segment tangent to a disk of radius 0.5 m at its midpoint (0, 0.5): that one point is
// covered, so the uncovered part is two stretches of 10 km, not one; the segment is 4e4 times
// the radius long, so the candidates are queried piece by piece.
TEST(CheckTrajectory, LongSegmentTangentToASmallDisk) {
  const core::Scenario sc = make_scenario({{0, 0}}, 0.5, {0, 0}, {0.25, 0});
  const TrajectoryCheck c = check_trajectory(sc, {{{-1e4, 0.5}, {1e4, 0.5}}, {}, {}});
  EXPECT_FALSE(c.feasible);
  ASSERT_EQ(c.uncovered.size(), 2u);
  EXPECT_NEAR(c.uncovered[0].length, 1e4, 1e-6);
  EXPECT_NEAR(c.uncovered[0].to.x(), 0.0, 1e-6);
  EXPECT_NEAR(c.uncovered[1].from.x(), 0.0, 1e-6);
  EXPECT_NEAR(c.uncovered_length, 2e4, 1e-6);
  EXPECT_FALSE(c.optimum.has_value());  // the start is not covered
  EXPECT_EQ(c.optimum_status, "start-uncovered");
}

TEST(CheckTrajectory, MalformedTrajectoriesThrow) {
  const core::Scenario sc = detour_scenario();
  EXPECT_THROW(check_trajectory(sc, {{{0, 0}}, {}, {}}), std::invalid_argument);
  EXPECT_THROW(check_trajectory(sc, {{{0, 0}, {std::nan(""), 0}}, {}, {}}), std::invalid_argument);
  EXPECT_THROW(check_trajectory(sc, {{{0, 0}, {1, 0}}, {3}, {}}), std::invalid_argument);
  EXPECT_THROW(check_trajectory(sc, {{{0, 0}, {1, 0}}, {}, {0.0}}), std::invalid_argument);
  EXPECT_THROW(check_trajectory(sc, {{{0, 0}, {1, 0}}, {}, {1.0, 0.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace cellfly::verify
