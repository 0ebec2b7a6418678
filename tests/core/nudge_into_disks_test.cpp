// nudge_into_serving_disks: handover points that rounding left outside a serving disk are moved
// inside both, decided exactly; a tangency at a point that is no double is reported.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cellfly/core/path_result.hpp"
#include "cellfly/geometry/exact_coverage.hpp"

namespace cellfly::core {
namespace {

TEST(NudgeIntoServingDisks, MovesACornerOneUlpOutsideIntoBothDisks) {
  // Unit circles at 0 and 1 cross at (1/2, sqrt(3)/2); one ulp above the rounded corner is
  // outside both.
  const std::vector<Disk> disks{{{0.0, 0.0}, 1.0}, {{1.0, 0.0}, 1.0}};
  const Vec2 corner(0.5, std::nextafter(std::nextafter(std::sqrt(0.75), 2.0), 2.0));
  ASSERT_FALSE(geometry::in_closed_disk_exactly(corner, disks[0]));
  std::vector<Vec2> points{{-0.5, 0.0}, corner, {1.5, 0.0}};
  EXPECT_EQ(nudge_into_serving_disks(points, {0, 1}, disks), 0);
  EXPECT_TRUE(geometry::in_closed_disk_exactly(points[1], disks[0]));
  EXPECT_TRUE(geometry::in_closed_disk_exactly(points[1], disks[1]));
  EXPECT_LT((points[1] - corner).norm(), 1e-14);  // the least move: ulps
  EXPECT_EQ(points.front(), Vec2(-0.5, 0.0));     // the ends stay as given
  EXPECT_EQ(points.back(), Vec2(1.5, 0.0));
}

TEST(NudgeIntoServingDisks, LeavesPointsThatAreInsideAlone) {
  const std::vector<Disk> disks{{{0.0, 0.0}, 1.0}, {{1.0, 0.0}, 1.0}};
  std::vector<Vec2> points{{-0.5, 0.0}, {0.5, 0.25}, {1.5, 0.0}};
  EXPECT_EQ(nudge_into_serving_disks(points, {0, 1}, disks), 0);
  EXPECT_EQ(points[1], Vec2(0.5, 0.25));
}

TEST(NudgeIntoServingDisks, ReportsATangencyAtAPointThatIsNoDouble) {
  // Radii 3 and 2 at distance 5 along (3, 4): they touch at (9/5, 12/5), which no double is.
  const std::vector<Disk> irrational{{{0.0, 0.0}, 3.0}, {{3.0, 4.0}, 2.0}};
  std::vector<Vec2> at_tangency{{-1.0, 0.0}, {1.8, 2.4}, {3.0, 5.0}};
  EXPECT_EQ(nudge_into_serving_disks(at_tangency, {0, 1}, irrational), 1);
}

}  // namespace
}  // namespace cellfly::core
