#include <gtest/gtest.h>

#include "cellfly/geometry/lens.hpp"
#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::geometry {
namespace {

// Segment (-2,0)->(2,0) through the unit disk: inside for x in [-1, 1], s in [0.25, 0.75].
TEST(SegmentDisk, ThroughTheMiddle) {
  const auto r = segment_disk_interval({-2, 0}, {2, 0}, {{0, 0}, 1.0});
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->lo, 0.25, 1e-9);
  EXPECT_NEAR(r->hi, 0.75, 1e-9);
}

TEST(SegmentDisk, MissesAndClipsToUnitInterval) {
  EXPECT_FALSE(segment_disk_interval({-2, 2}, {2, 2}, {{0, 0}, 1.0}).has_value());
  EXPECT_FALSE(segment_disk_interval({2, 0}, {3, 0}, {{0, 0}, 1.0}).has_value());
  const auto inside = segment_disk_interval({-0.5, 0}, {0.5, 0}, {{0, 0}, 1.0});
  ASSERT_TRUE(inside.has_value());
  EXPECT_EQ(inside->lo, 0.0);
  EXPECT_EQ(inside->hi, 1.0);
}

TEST(SegmentDisk, ZeroLengthSegment) {
  EXPECT_TRUE(segment_disk_interval({0.5, 0}, {0.5, 0}, {{0, 0}, 1.0}).has_value());
  EXPECT_FALSE(segment_disk_interval({1.5, 0}, {1.5, 0}, {{0, 0}, 1.0}).has_value());
}

// Grazing line y = 1 touches the unit circle at (0,1): within tolerance it meets the disk.
TEST(SegmentDisk, TangentLineTouches) {
  const auto r = segment_disk_interval({-1, 1}, {1, 1}, {{0, 0}, 1.0});
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(0.5 * (r->lo + r->hi), 0.5, 1e-6);
}

TEST(Lens, ClipAndCentreLineEnds) {
  const Lens lens{{{0, 0}, 1.0}, {{1.6, 0}, 1.0}};
  // Along the x axis the lens spans x in [0.6, 1.0].
  const auto c = lens.clip({-1, 0}, {3, 0});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(-1 + 4 * c->lo, 0.6, 1e-9);
  EXPECT_NEAR(-1 + 4 * c->hi, 1.0, 1e-9);
  const auto ends = lens.centre_line_ends({1, 0});
  EXPECT_NEAR(ends.on_a.x(), 1.0, 1e-15);  // on circle a
  EXPECT_NEAR(ends.on_b.x(), 0.6, 1e-15);  // on circle b
}

// Minimising c.u over the lens of unit disks at (0,0), (1.6,0):
// c = (0,1): the lowest point is the lower corner (0.8,-0.6) (arc bottoms are outside the
// other disk); c = (-1,0): the leftmost point of disk b, (0.6, 0), lies in disk a.
TEST(Lens, MinimiseLinearByHand) {
  const Lens lens{{{0, 0}, 1.0}, {{1.6, 0}, 1.0}};
  const Vec2 down = lens.minimise_linear({0, 1});
  EXPECT_NEAR(down.x(), 0.8, 1e-12);
  EXPECT_NEAR(down.y(), -0.6, 1e-12);
  const Vec2 left = lens.minimise_linear({-1, 0});
  EXPECT_NEAR(left.x(), 1.0, 1e-12);  // -c points to +x: the rightmost point of disk a
  const Vec2 right = lens.minimise_linear({1, 0});
  EXPECT_NEAR(right.x(), 0.6, 1e-12);
  EXPECT_NEAR(right.y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace cellfly::geometry
