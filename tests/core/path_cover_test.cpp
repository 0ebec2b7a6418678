#include <gtest/gtest.h>

#include "cellfly/core/path_cover.hpp"

namespace cellfly::core {
namespace {

// Three disks of radius 5 along the x axis at 0, 8, 16, and a small disk (radius 3 at x = 4)
// that the nearest-station association would pass through but no cover needs.
Scenario row_with_redundant_disk() {
  Scenario sc = make_scenario({{0, 0}, {8, 0}, {16, 0}}, 5.0, {0, 0}, {16, 0});
  sc.stations.push_back({"d", {4, 0}, 3.0});
  return sc;
}

TEST(PathCover, SkipsTheRedundantDiskOnAStraightRow) {
  const Scenario sc = row_with_redundant_disk();
  // A reaches x = 5, B (from 3 to 13) reaches furthest from there, then C reaches the goal.
  EXPECT_EQ(fewest_stations_along(sc, {{0, 0}, {16, 0}}), (std::vector<int>{0, 1, 2}));
}

TEST(PathCover, FollowsABend) {
  // An L: (0,0) -> (10,0) -> (10,10); A covers the first half of the first leg, B the rest of
  // it and the corner, C the second leg's far end only.
  const Scenario sc = make_scenario({{0, 0}, {9, 0}, {10, 9}}, 5.5, {0, 0}, {10, 10});
  EXPECT_EQ(fewest_stations_along(sc, {{0, 0}, {10, 0}, {10, 10}}), (std::vector<int>{0, 1, 2}));
}

TEST(PathCover, EmptyWhenThePathLeavesTheUnion) {
  const Scenario sc = make_scenario({{0, 0}, {16, 0}}, 5.0, {0, 0}, {16, 0});
  EXPECT_TRUE(fewest_stations_along(sc, {{0, 0}, {16, 0}}).empty());
}

TEST(PathCover, OneStationForAZeroLengthPath) {
  const Scenario sc = make_scenario({{50, 0}, {0, 0}}, 5.0, {1, 1}, {1, 1});
  EXPECT_EQ(fewest_stations_along(sc, {{1, 1}}), (std::vector<int>{1}));
}

TEST(PathCover, TangentDisksHandOverAtTheTouchingPoint) {
  const Scenario sc = make_scenario({{0, 0}, {10, 0}}, 5.0, {-2, 0}, {12, 0});
  EXPECT_EQ(fewest_stations_along(sc, {{-2, 0}, {12, 0}}), (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace cellfly::core
