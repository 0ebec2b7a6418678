// The outage-dp baseline: hand cases, the exact outage method as a floor, and convergence of
// its length to the exact optimum as the grid step shrinks.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/outage_dp/outage_dp_planner.hpp"
#include "cellfly/core/outage_dp/segment_outage.hpp"
#include "cellfly/core/outage_pieces.hpp"
#include "core/support/random_outage_map.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"

namespace cellfly::core::outage_dp {
namespace {

PlanResult plan_dp(const Scenario& sc, double grid, int neighbours = 16) {
  OutageDpOptions o;
  o.grid = grid;
  o.neighbours = neighbours;
  return OutageDpPlanner(o).plan(sc);
}

// Every piece of the path outside the union, measured again here, within the scenario's limits.
void expect_within_limits(const Scenario& sc, const PlanResult& r) {
  const outage::OutageLengths limits = outage::outage_lengths(sc);
  double total = 0.0;
  for (const OutagePiece& p : measure_outage_pieces(sc.disks(), r.waypoints, sc.uav.speed)) {
    EXPECT_LE(p.length, limits.max_piece + 1e-9);
    total += p.length;
  }
  EXPECT_LE(total, limits.total + 1e-9);
  ASSERT_TRUE(r.outage.has_value());
  EXPECT_TRUE(meets_limits(*r.outage));
}

TEST(SegmentOutage, PiecesAtTheEndsAndInside) {
  const std::vector<Disk> disks = {{{0.0, 0.0}, 1.0}, {{3.0, 0.0}, 1.0}};
  // From (-2, 0) to (5, 0): out 1, in 2, out 1, in 2, out 1.
  const SegmentOutage s = segment_outage({-2.0, 0.0}, {5.0, 0.0}, disks);
  EXPECT_FALSE(s.through);
  EXPECT_NEAR(s.lead, 1.0, 1e-12);
  EXPECT_NEAR(s.inner, 1.0, 1e-12);
  EXPECT_NEAR(s.trail, 1.0, 1e-12);
  EXPECT_NEAR(s.total, 3.0, 1e-12);
  const SegmentOutage away = segment_outage({0.0, 5.0}, {3.0, 5.0}, disks);
  EXPECT_TRUE(away.through);
  EXPECT_NEAR(away.total, 3.0, 1e-12);
  const std::vector<Disk> wide = {{{1.5, 0.0}, 1.5}};
  EXPECT_TRUE(segment_outage({0.0, 0.0}, {3.0, 0.0}, wide).covered());
  // A piece carried in continues; a covered end ends it.
  OutageRun out;
  ASSERT_TRUE(advance_run({0.5, 0.5}, segment_outage({1.5, 0.0}, {3.0, 0.0}, disks), 1.0, 10.0, out));
  EXPECT_DOUBLE_EQ(out.current, 0.0);
  EXPECT_DOUBLE_EQ(out.total, 1.0);
  EXPECT_FALSE(advance_run({0.6, 0.6}, segment_outage({1.5, 0.0}, {3.0, 0.0}, disks), 1.0, 10.0, out));
  EXPECT_FALSE(advance_run({0.0, 0.0}, segment_outage({0.0, 0.0}, {3.0, 0.0}, disks), 1.0, 0.9, out));
}

// Two unit disks with a gap of 1 on the grid line y = 0: the straight bridge when each outage
// may last 1.5 s at 1 m/s; no path when it may last 0.9 s (no path at all meets that).
TEST(OutageDp, BridgeAboveAndBelowTheGap) {
  Scenario sc = make_scenario({{0.0, 0.0}, {3.0, 0.0}}, 1.0, {-0.5, 0.0}, {3.5, 0.0});
  sc.uav.speed = 1.0;
  sc.outage.max_duration_s = 1.5;
  const PlanResult r = plan_dp(sc, 0.25);
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.method, "outage-dp");
  EXPECT_NEAR(r.length, 4.0, 1e-12);
  ASSERT_EQ(r.outage->pieces.size(), 1u);
  EXPECT_NEAR(r.outage->pieces[0].from.x(), 1.0, 1e-12);
  EXPECT_NEAR(r.outage->pieces[0].to.x(), 2.0, 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1}));
  expect_within_limits(sc, r);
  sc.outage.max_duration_s = 0.9;
  EXPECT_EQ(plan_dp(sc, 0.25).status, PlanStatus::Disconnected);
  EXPECT_EQ(outage::OutagePlanner().plan(sc).status, PlanStatus::Disconnected);
}

// Three disks in a row, two gaps of 1: the total limit counts both.
TEST(OutageDp, TotalLimitCountsEveryGap) {
  Scenario sc = make_scenario({{0.0, 0.0}, {3.0, 0.0}, {6.0, 0.0}}, 1.0, {-0.5, 0.0}, {6.5, 0.0});
  sc.uav.speed = 2.0;
  sc.outage.total_duration_s = 1.25;  // 2.5 m
  const PlanResult r = plan_dp(sc, 0.25);
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 7.0, 1e-12);
  EXPECT_NEAR(r.outage->total_duration, 1.0, 1e-12);
  ASSERT_EQ(r.outage->pieces.size(), 2u);
  expect_within_limits(sc, r);
  sc.outage.total_duration_s = 0.75;  // 1.5 m: one gap, not two
  EXPECT_EQ(plan_dp(sc, 0.25).status, PlanStatus::Disconnected);
  sc.outage.total_duration_s.reset();
  sc.outage.max_duration_s = 0.55;  // each gap alone is allowed
  EXPECT_TRUE(plan_dp(sc, 0.25).feasible());
  sc.outage.total_duration_s = 0.75;
  EXPECT_EQ(plan_dp(sc, 0.25).status, PlanStatus::Disconnected);
}

TEST(OutageDp, UncoveredEndsAndBadOptions) {
  Scenario sc = make_scenario({{0.0, 0.0}}, 1.0, {-2.0, 0.0}, {0.5, 0.0});
  sc.outage.max_duration_s = 100.0;
  EXPECT_EQ(plan_dp(sc, 0.1).status, PlanStatus::StartUncovered);
  std::swap(sc.start, sc.goal);
  EXPECT_EQ(plan_dp(sc, 0.1).status, PlanStatus::GoalUncovered);
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    OutageDpOptions o;
    o.grid = bad;
    EXPECT_THROW(OutageDpPlanner{o}, std::invalid_argument);
  }
  OutageDpOptions o;
  o.neighbours = 4;
  EXPECT_THROW(OutageDpPlanner{o}, std::invalid_argument);
}

// Zero tolerance: the grid path stays in the coverage and is no shorter than the exact optimum.
TEST(OutageDp, ZeroToleranceStaysCovered) {
  std::mt19937 rng(3);
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Scenario sc = cellfly::testing::random_outage_map(rng, 7);
    const PlanResult exact = visibility::VisibilityPlanner().plan(sc);
    const PlanResult dp = plan_dp(sc, 0.1);
    if (!exact.feasible()) {
      EXPECT_FALSE(dp.feasible()) << "trial " << trial << ": a feasible path where none exists";
      continue;
    }
    if (!dp.feasible()) continue;
    ++compared;
    EXPECT_TRUE(measure_outage_pieces(sc.disks(), dp.waypoints, sc.uav.speed).empty()) << "trial " << trial;
    EXPECT_GE(dp.length, exact.length * (1.0 - 1e-9)) << "trial " << trial;
  }
  EXPECT_GE(compared, 5);
}

// Seeded instances (missions at least 2 m, 40 fine grid steps, long) under each limit: every
// DP path meets the limits measured exactly and is no shorter than the exact optimum; where
// the exact method finds no path neither does the DP. The mean relative excess over the
// optimum falls from a coarse grid (0.4 m) to a fine one (0.05 m), where it is below 5 %, and
// below 10 % on each instance. It does not vanish as the grid shrinks: a path of the 16 moves
// is up to 1 / cos(13.3 deg) - 1 = 2.75 % longer than the segment it follows, and a tight
// total limit costs the grid more (7.8 % on one of these instances).
TEST(OutageDp, AboveTheExactOptimumAndConverging) {
  std::mt19937 rng(11);
  int both = 0;
  int exact_feasible = 0;
  int fine_feasible = 0;
  double coarse_excess = 0.0;
  double fine_excess = 0.0;
  for (int trial = 0; trial < 24; ++trial) {
    const Scenario base = cellfly::testing::random_outage_map(rng, 6);
    if ((base.goal - base.start).norm() < 2.0) continue;  // a mission many grid steps long
    for (int limit = 0; limit < 2; ++limit) {
      Scenario sc = base;
      if (limit == 0) {
        sc.outage.max_duration_s = 0.4;
      } else {
        sc.outage.total_duration_s = 0.6;
      }
      const PlanResult exact = outage::OutagePlanner().plan(sc);
      const PlanResult coarse = plan_dp(sc, 0.4);
      const PlanResult fine = plan_dp(sc, 0.05);
      if (!exact.feasible()) {
        EXPECT_FALSE(coarse.feasible()) << "trial " << trial;
        EXPECT_FALSE(fine.feasible()) << "trial " << trial;
        continue;
      }
      ++exact_feasible;
      for (const PlanResult* r : {&coarse, &fine}) {
        if (!r->feasible()) continue;
        expect_within_limits(sc, *r);
        EXPECT_GE(r->length, exact.length * (1.0 - 1e-9)) << "trial " << trial;
        EXPECT_NEAR(r->length, polyline_length(r->waypoints), 1e-9 * r->length);
      }
      if (fine.feasible()) {
        ++fine_feasible;
        EXPECT_LT(fine.length, exact.length * 1.10) << "trial " << trial;
      }
      if (coarse.feasible() && fine.feasible()) {
        ++both;
        coarse_excess += coarse.length / exact.length - 1.0;
        fine_excess += fine.length / exact.length - 1.0;
      }
    }
  }
  EXPECT_GE(exact_feasible, 8);
  EXPECT_GE(fine_feasible, exact_feasible * 3 / 4) << "the fine grid finds most feasible missions";
  ASSERT_GE(both, 4);
  EXPECT_LT(fine_excess, coarse_excess);
  EXPECT_LT(fine_excess / both, 0.05) << "mean excess at the fine grid";
}

// With zero tolerance there is one outage level and the search is an exact shortest path on
// the grid graph; the graph of sixteen moves contains that of eight.
TEST(OutageDp, SixteenNeighboursNoLongerThanEight) {
  std::mt19937 rng(21);
  int compared = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const Scenario sc = cellfly::testing::random_outage_map(rng, 6);
    const PlanResult r8 = plan_dp(sc, 0.1, 8);
    const PlanResult r16 = plan_dp(sc, 0.1, 16);
    EXPECT_TRUE(!r8.feasible() || r16.feasible()) << "trial " << trial;
    if (!r8.feasible() || !r16.feasible()) continue;
    ++compared;
    EXPECT_LE(r16.length, r8.length * (1.0 + 1e-12)) << "trial " << trial;
  }
  EXPECT_GE(compared, 2);
}

}  // namespace
}  // namespace cellfly::core::outage_dp
