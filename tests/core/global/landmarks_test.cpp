#include "global/landmarks.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cellfly/geometry/tolerance.hpp"
#include "core/global/brute_force_shortest_path.hpp"
#include "core/support/seeded_property.hpp"
#include "support/uniform_in.hpp"

namespace cellfly::core::global {
namespace {

using cellfly::testing::uniform_in;

// The landmarks' distances are the coverage's shortest-path distances (against the naive
// visibility graph of the tests), and the bound never exceeds the distance left to a goal.
TEST(LandmarksProperty, DistancesAreShortestPathsAndBoundsHold) {
  cellfly::testing::check_seeded(
      [] {
        std::vector<geometry::Disk> disks;
        const int n = *uniform_in(3, 21);
        const int side = *uniform_in(1500, 4001);
        for (int i = 0; i < n; ++i) {
          disks.push_back(
              {{static_cast<double>(*uniform_in(0, side)), static_cast<double>(*uniform_in(0, side))}, 500.0});
        }
        const double tol = 2.0 * geometry::slack(500.0);
        const geometry::CoverageDecomposition dec = geometry::decompose_coverage(disks);
        geometry::CornerGraphOptions options;
        options.max_steps_per_corner = std::numeric_limits<double>::infinity();
        const auto g = geometry::build_corner_graph(dec, tol, options);
        RC_ASSERT(g.has_value());
        if (g->corner_count() == 0) return;
        const std::size_t wanted = static_cast<std::size_t>(*uniform_in(1, 5));
        const Landmarks lm = choose_landmarks(dec, *g, tol, wanted);
        RC_ASSERT(lm.count() >= 1);
        RC_ASSERT(lm.count() <= wanted);
        std::vector<int> distinct = lm.corners;
        std::sort(distinct.begin(), distinct.end());
        RC_ASSERT(std::unique(distinct.begin(), distinct.end()) == distinct.end());
        for (std::size_t k = 0; k < lm.count(); ++k) {
          const geometry::Vec2& from = g->corners[static_cast<std::size_t>(lm.corners[k])];
          for (std::size_t v = 0; v < g->corner_count(); ++v) {
            const auto bf = cellfly::testing::brute_force_shortest_path(disks, from, g->corners[v]);
            const double got = lm.row(static_cast<int>(v))[k];
            RC_LOG() << "landmark " << k << " corner " << v << ": " << got << " vs " << bf.length << "\n";
            if (!bf.found) {
              RC_ASSERT(got == Landmarks::kUnreached);
            } else {
              RC_ASSERT(std::abs(got - bf.length) <= 1e-9 * std::max(1.0, bf.length));
            }
          }
        }
        // A goal anywhere in the coverage: its landmark distances through the corners it sees.
        const geometry::Disk& host = disks[static_cast<std::size_t>(*uniform_in(0, n))];
        const geometry::Vec2 goal = host.center + geometry::Vec2(*uniform_in(-350, 351), *uniform_in(-350, 351));
        std::vector<double> to_goal(lm.count(), Landmarks::kUnreached);
        for (std::size_t k = 0; k < lm.count(); ++k) {
          const geometry::Vec2& from = g->corners[static_cast<std::size_t>(lm.corners[k])];
          const auto bf = cellfly::testing::brute_force_shortest_path(disks, from, goal);
          if (bf.found) to_goal[k] = bf.length;
        }
        for (std::size_t v = 0; v < g->corner_count(); ++v) {
          const auto left = cellfly::testing::brute_force_shortest_path(disks, g->corners[v], goal);
          if (!left.found) continue;
          RC_ASSERT(lm.bound(static_cast<int>(v), to_goal.data()) <= left.length + 1e-9 * std::max(1.0, left.length));
        }
      },
      4401, 100);
}

// The budget left after the sweeps (4.2 edge scans per step), divided by the edges, within 4..20.
TEST(Landmarks, AutomaticCountFillsTheBudgetLeftByTheSweeps) {
  geometry::CornerGraph g;
  g.edges.resize(3'000'000);
  g.sweep_steps = 2'000'000;
  EXPECT_EQ(automatic_landmark_count(g, 52.2e6), 14U);  // (52.2 - 8.4) / 3 = 14.6, rounded down
  g.sweep_steps = 1'000'000;
  EXPECT_EQ(automatic_landmark_count(g, 52.2e6), 16U);  // (52.2 - 4.2) / 3
  g.sweep_steps = 20'000'000;
  EXPECT_EQ(automatic_landmark_count(g, 52e6), 4U);  // nothing left: the fewest
  g.edges.resize(1'000'000);
  g.sweep_steps = 0;
  EXPECT_EQ(automatic_landmark_count(g, 52e6), 20U);  // room for 52: the most
  g.edges.clear();
  EXPECT_EQ(automatic_landmark_count(g, 52e6), 20U);
}

}  // namespace
}  // namespace cellfly::core::global
