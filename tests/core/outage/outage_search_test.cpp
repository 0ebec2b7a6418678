// The outage method: branch and bound against exhaustive enumeration, the two limits, and
// the measured outage pieces.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/outage/outage_search.hpp"
#include "cellfly/core/outage_pieces.hpp"
#include "core/support/random_outage_map.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"

namespace cellfly::core::outage {
namespace {

Scenario with_max_outage(Scenario sc, double seconds) {
  sc.outage.max_duration_s = seconds;
  return sc;
}

// Every simple sequence of the outage graph from a start station to a goal station, each
// solved; the shortest length (+inf when none is feasible).
double exhaustive_optimum(const Scenario& sc, const OutageLengths& limits) {
  const auto graph = outage_graph(sc, limits);
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> sequence;
  std::vector<char> used(sc.stations.size(), 0);
  std::function<void()> extend = [&]() {
    const OutageSequenceProblem p = make_outage_problem(sc, sequence, limits);
    if (outage_sequence_feasible(p)) best = std::min(best, solve_outage_sequence(p).length);
    for (int j : graph[static_cast<std::size_t>(sequence.back())]) {
      if (used[static_cast<std::size_t>(j)]) continue;
      used[static_cast<std::size_t>(j)] = 1;
      sequence.push_back(j);
      if (outage_sequence_feasible(make_outage_problem(sc, sequence, limits), true)) extend();
      sequence.pop_back();
      used[static_cast<std::size_t>(j)] = 0;
    }
  };
  for (std::size_t i = 0; i < sc.stations.size(); ++i) {
    if (!sc.disk(i).contains(sc.start)) continue;
    used[i] = 1;
    sequence = {static_cast<int>(i)};
    extend();
    used[i] = 0;
  }
  return best;
}

// Two unit disks with a gap of 1: T_max below the gap's duration is no mission; above it, the
// straight line with one outage piece of length 1.
TEST(OutagePlanner, BridgeBelowAndAboveTheGap) {
  Scenario sc = make_scenario({{0.0, 0.0}, {3.0, 0.0}}, 1.0, {-0.5, 0.0}, {3.5, 0.0});
  sc.uav.speed = 10.0;
  OutagePlanner planner;
  EXPECT_EQ(planner.plan(with_max_outage(sc, 0.09)).status, PlanStatus::Disconnected);
  const PlanResult r = planner.plan(with_max_outage(sc, 0.12));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 4.0, 4e-9);
  EXPECT_NEAR(r.time, 0.4, 4e-10);
  ASSERT_TRUE(r.outage.has_value());
  ASSERT_EQ(r.outage->pieces.size(), 1u);
  EXPECT_NEAR(r.outage->pieces[0].from.x(), 1.0, 1e-9);
  EXPECT_NEAR(r.outage->pieces[0].to.x(), 2.0, 1e-9);
  EXPECT_NEAR(r.outage->pieces[0].length, 1.0, 1e-9);
  EXPECT_NEAR(r.outage->max_duration, 0.1, 1e-10);
  EXPECT_NEAR(r.outage->total_duration, 0.1, 1e-10);
  EXPECT_TRUE(meets_limits(*r.outage));
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1}));
}

// A third disk in the gap's way: the path crosses two gaps of 0.5 instead of one of 2.
TEST(OutagePlanner, StepsThroughAMiddleDisk) {
  Scenario sc = make_scenario({{0.0, 0.0}, {2.5, 0.0}, {5.0, 0.0}}, 1.0, {0.0, 0.0}, {5.0, 0.0});
  sc.uav.speed = 1.0;
  const PlanResult r = OutagePlanner().plan(with_max_outage(sc, 0.6));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 5.0, 5e-9);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(r.outage->pieces.size(), 2u);
  EXPECT_NEAR(r.outage->total_duration, 1.0, 1e-9);
  // The total limit: 1 s is enough for both crossings, 0.9 s is not.
  sc.outage.total_duration_s = 1.01;
  EXPECT_TRUE(OutagePlanner().plan(sc).feasible());
  sc.outage.total_duration_s = 0.9;
  EXPECT_EQ(OutagePlanner().plan(sc).status, PlanStatus::Disconnected);
  sc.outage.max_duration_s.reset();
  EXPECT_EQ(OutagePlanner().plan(sc).status, PlanStatus::Disconnected);
}

// Zero tolerance gives today's exact optimum; a tolerance of |s - t| / V the straight segment.
TEST(OutagePlanner, TheTwoLimits) {
  std::mt19937 rng(5);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Scenario sc = cellfly::testing::random_outage_map(rng, 7);
    const PlanResult reference = visibility::VisibilityPlanner().plan(sc);
    Scenario zero = sc;
    zero.outage.max_duration_s = 0.0;
    const PlanResult r = OutagePlanner().plan(zero);
    EXPECT_EQ(r.status, reference.status) << "trial " << trial;
    if (reference.feasible() && r.feasible()) {
      EXPECT_NEAR(r.length, reference.length, 1e-9 * reference.length) << "trial " << trial;
      EXPECT_TRUE(r.outage->pieces.empty());
      ++compared;
    }
    EXPECT_EQ(OutagePlanner().plan(sc).status, reference.status) << "no limit given is zero tolerance";
    const double straight = (sc.goal - sc.start).norm();
    for (bool total : {false, true}) {
      Scenario wide = sc;
      (total ? wide.outage.total_duration_s : wide.outage.max_duration_s) = straight / sc.uav.speed;
      const PlanResult w = OutagePlanner().plan(wide);
      ASSERT_TRUE(w.feasible());
      EXPECT_NEAR(w.length, straight, 1e-9 * straight) << "trial " << trial;
    }
  }
  EXPECT_GE(compared, 10);
}

// Branch and bound against every sequence solved, on small random maps and limits; and the
// optimum never grows with the limit.
TEST(OutagePlanner, BranchAndBoundEqualsEnumeration) {
  std::mt19937 rng(9);
  int feasible = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const Scenario sc = cellfly::testing::random_outage_map(rng, 6);
    double previous[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (double seconds : {0.0, 0.2, 0.5, 1.0}) {
      for (bool total : {false, true}) {
        Scenario limited = sc;
        (total ? limited.outage.total_duration_s : limited.outage.max_duration_s) = seconds;
        const OutageLengths limits = outage_lengths(limited);
        const double expected = exhaustive_optimum(limited, limits);
        OutageSearchOptions o;
        o.limits = limits;
        const OutageSearchResult r = search_outage_sequences(limited, o);
        ASSERT_EQ(r.found, std::isfinite(expected)) << "trial " << trial << " T " << seconds;
        if (!r.found) continue;
        ++feasible;
        EXPECT_NEAR(r.best.length, expected, 1e-9 * expected) << "trial " << trial << " T " << seconds;
        EXPECT_LE(std::min(r.pruned_bound, r.best.lower_bound), r.best.length);
        // The optimum never grows with the limit, T_max or T_tot; and a total limit is at
        // least as strict as the same maximum limit.
        EXPECT_LE(r.best.length, previous[total] * (1.0 + 1e-9)) << (total ? "monotone in T_tot" : "monotone in T_max");
        previous[total] = r.best.length;
        if (total) {
          Scenario as_max = sc;
          as_max.outage.max_duration_s = seconds;
          OutageSearchOptions m;
          m.limits = outage_lengths(as_max);
          const OutageSearchResult rm = search_outage_sequences(as_max, m);
          ASSERT_TRUE(rm.found);
          EXPECT_LE(rm.best.length, r.best.length * (1.0 + 1e-9)) << "trial " << trial << " T " << seconds;
        }
      }
    }
  }
  EXPECT_GE(feasible, 30);
}

}  // namespace
}  // namespace cellfly::core::outage
