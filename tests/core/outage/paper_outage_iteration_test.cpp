// The paper's iteration extended to outage legs (paper::alternate_outage_pairs, and the paper
// method under outage limits) against the exact outage optimum.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/outage/outage_search.hpp"
#include "cellfly/core/outage/outage_solver.hpp"
#include "cellfly/core/outage_pieces.hpp"
#include "core/support/random_outage_map.hpp"
#include "cellfly/core/paper/outage_alternating_iteration.hpp"
#include "cellfly/core/paper/paper_planner.hpp"

namespace cellfly::core::paper {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two unit disks 3 apart (gap 1) with the start and goal on the centre line: the straight
// line 4 when D >= 1, reached from the centre-line start in one sweep.
TEST(PaperOutageIteration, BridgeOnTheCentreLine) {
  outage::OutageSequenceProblem p;
  p.start = {-0.5, 0.0};
  p.goal = {3.5, 0.0};
  p.disks = {{{0.0, 0.0}, 1.0}, {{3.0, 0.0}, 1.0}};
  p.limits.max_piece = 1.2;
  const OutageAlternatingResult r = alternate_outage_pairs(p);
  EXPECT_NEAR(r.length, 4.0, 4e-9);
  EXPECT_TRUE(r.converged);
  ASSERT_EQ(r.points.size(), 4u);
  EXPECT_LE((r.points[2] - r.points[1]).norm(), 1.2);
}

// Overlapping disks 1.6 apart, start and goal at height 0.95: with D = 1 the straight line 2
// (its gap 0.9755 fits) cuts across the notch; from the lens-centre start the pair splits.
TEST(PaperOutageIteration, NotchCutAcross) {
  outage::OutageSequenceProblem p;
  p.start = {-0.2, 0.95};
  p.goal = {1.8, 0.95};
  p.disks = {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}};
  p.limits.max_piece = 1.0;
  const OutageAlternatingResult r = alternate_outage_pairs(p);
  EXPECT_NEAR(r.length, 2.0, 2e-9);
}

// On seeded random maps and limits of either kind, the paper method with outage legs gives a
// path that meets the limits (measured against the union), is no shorter than the exact
// optimum (to 1e-9 relative), and is within 1e-3 relative of it under the max limit alone,
// 5e-2 with a total limit. Zero tolerance is today's paper answer.
TEST(PaperOutageIteration, FeasibleAndNearTheExactOptimumOnRandomMaps) {
  std::mt19937 rng(23);
  int compared = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    Scenario sc = cellfly::testing::random_outage_map(rng, 7);
    const Scenario plain = sc;
    const PlanResult today = PaperPlanner().plan(plain);
    Scenario zero = sc;
    zero.outage.max_duration_s = 0.0;
    const PlanResult zero_tolerance = PaperPlanner().plan(zero);
    EXPECT_EQ(zero_tolerance.status, today.status) << "trial " << trial;
    if (today.feasible()) {
      EXPECT_EQ(zero_tolerance.length, today.length) << "trial " << trial;
      EXPECT_EQ(zero_tolerance.waypoints, today.waypoints) << "trial " << trial;
      EXPECT_FALSE(today.outage.has_value());
    }
    for (int kind = 0; kind < 3; ++kind) {
      Scenario limited = sc;
      const double seconds = 0.2 + 0.3 * kind;  // 0.4 m .. 1.6 m at 2 m/s
      if (kind != 1) limited.outage.max_duration_s = seconds;
      if (kind != 0) limited.outage.total_duration_s = 2.0 * seconds;
      const PlanResult exact = outage::OutagePlanner().plan(limited);
      const PlanResult paper = PaperPlanner().plan(limited);
      ASSERT_EQ(paper.status, exact.status) << "trial " << trial << " kind " << kind;
      if (!exact.feasible()) continue;
      EXPECT_EQ(paper.method, "paper");
      EXPECT_EQ(paper.sequence, exact.sequence);
      ASSERT_TRUE(paper.outage.has_value());
      EXPECT_TRUE(meets_limits(*paper.outage)) << "trial " << trial << " kind " << kind;
      EXPECT_GE(paper.length, exact.length * (1.0 - 1e-9)) << "trial " << trial << " kind " << kind;
      const double excess = (paper.length - exact.length) / exact.length;
      // The total limit couples the pairs and the iteration can stop short (2.1e-2 seen).
      EXPECT_LE(excess, kind == 0 ? 1e-3 : 5e-2) << "trial " << trial << " kind " << kind;
      worst = std::max(worst, excess);
      ++compared;
    }
  }
  EXPECT_GE(compared, 20);
  RecordProperty("worst_relative_excess", std::to_string(worst));
}

}  // namespace
}  // namespace cellfly::core::paper
