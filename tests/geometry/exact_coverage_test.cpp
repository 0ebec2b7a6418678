// exact_segment_coverage on hand-computed cases: tangencies, and grazes by one ulp either way.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cellfly/geometry/exact_coverage.hpp"

namespace cellfly::geometry {
namespace {

const Disk kUnit{{0.0, 0.0}, 1.0};

TEST(ExactCoverage, PointInClosedDisk) {
  EXPECT_TRUE(in_closed_disk_exactly({1.0, 0.0}, kUnit));
  EXPECT_FALSE(in_closed_disk_exactly({std::nextafter(1.0, 2.0), 0.0}, kUnit));
  EXPECT_TRUE(in_closed_disk_exactly({std::nextafter(1.0, 0.0), 0.0}, kUnit));
  // 3-4-5: (3, 4) is on the circle of radius 5 about the origin, one ulp further is not.
  EXPECT_TRUE(in_closed_disk_exactly({3.0, 4.0}, {{0.0, 0.0}, 5.0}));
  EXPECT_FALSE(in_closed_disk_exactly({3.0, std::nextafter(4.0, 5.0)}, {{0.0, 0.0}, 5.0}));
  EXPECT_FALSE(in_closed_disk_exactly({3.0, 4.0}, {{0.0, 0.0}, std::nextafter(5.0, 0.0)}));
}

// The line y = 1 touches the unit circle at (0, 1) only: (-2, 1) -> (2, 1) is uncovered but
// for t = 1/2, so two pieces [0, 1/2) and (1/2, 1], of length 2 each.
TEST(ExactCoverage, TangentFromOutsideTouchesAtOnePoint) {
  const std::vector<Disk> disks{kUnit};
  const SegmentCoverage c = exact_segment_coverage({-2.0, 1.0}, {2.0, 1.0}, disks);
  EXPECT_FALSE(c.covered);
  ASSERT_EQ(c.uncovered.size(), 2u);
  EXPECT_EQ(c.uncovered[0].lo, 0.0);
  EXPECT_TRUE(c.uncovered[0].lo_closed);
  EXPECT_NEAR(c.uncovered[0].hi, 0.5, 1e-15);
  EXPECT_FALSE(c.uncovered[0].hi_closed);
  EXPECT_NEAR(c.uncovered[1].lo, 0.5, 1e-15);
  EXPECT_FALSE(c.uncovered[1].lo_closed);
  EXPECT_EQ(c.uncovered[1].hi, 1.0);
  EXPECT_TRUE(c.uncovered[1].hi_closed);
  EXPECT_NEAR(c.uncovered_length, 4.0, 1e-12);
  ASSERT_TRUE(c.first_uncovered.has_value());
  EXPECT_EQ(*c.first_uncovered, 0.0);
  // The farthest points are the ends, sqrt(5) - 1 from the disk; the bound is rigorous and,
  // with 32 sub-pieces per piece, within half a sub-piece (2 / 64) of it.
  EXPECT_GE(c.max_violation_m, std::sqrt(5.0) - 1.0);
  EXPECT_LE(c.max_violation_m, std::sqrt(5.0) - 1.0 + 2.0 / 64.0 + 1e-12);
}

// Unit disks about (0, 0) and (2, 0) touch at (1, 0), a double: the centre line is covered.
TEST(ExactCoverage, TangentDisksThroughTheirTouchingPoint) {
  const std::vector<Disk> disks{kUnit, {{2.0, 0.0}, 1.0}};
  const SegmentCoverage c = exact_segment_coverage({0.0, 0.0}, {2.0, 0.0}, disks);
  EXPECT_TRUE(c.covered);
  EXPECT_TRUE(c.uncovered.empty());
  EXPECT_FALSE(c.first_uncovered.has_value());
  EXPECT_EQ(c.max_violation_m, 0.0);
  // Also in the other order of the disks and of the ends.
  const std::vector<Disk> swapped{disks[1], disks[0]};
  EXPECT_TRUE(exact_segment_coverage({2.0, 0.0}, {0.0, 0.0}, swapped).covered);
}

// The same disks, the segment at y = 1/2: disk 0 covers x <= sqrt(3)/2, disk 1 x >= 2 - sqrt(3)/2,
// leaving the open gap t in (sqrt(3)/4, 1 - sqrt(3)/4) of length 2 - sqrt(3); its farthest point
// (1, 1/2) is sqrt(5)/2 - 1 from both disks.
TEST(ExactCoverage, TangentDisksMissingTheirTouchingPoint) {
  const std::vector<Disk> disks{kUnit, {{2.0, 0.0}, 1.0}};
  const SegmentCoverage c = exact_segment_coverage({0.0, 0.5}, {2.0, 0.5}, disks);
  EXPECT_FALSE(c.covered);
  ASSERT_EQ(c.uncovered.size(), 1u);
  EXPECT_NEAR(c.uncovered[0].lo, std::sqrt(3.0) / 4.0, 1e-15);
  EXPECT_NEAR(c.uncovered[0].hi, 1.0 - std::sqrt(3.0) / 4.0, 1e-15);
  EXPECT_FALSE(c.uncovered[0].lo_closed);
  EXPECT_FALSE(c.uncovered[0].hi_closed);
  EXPECT_NEAR(c.uncovered_length, 2.0 - std::sqrt(3.0), 1e-14);
  ASSERT_TRUE(c.first_uncovered.has_value());
  EXPECT_NEAR(*c.first_uncovered, std::sqrt(3.0) / 4.0, 1e-15);
  const double worst = std::sqrt(1.25) - 1.0;
  EXPECT_GE(c.max_violation_m, worst);
  EXPECT_LE(c.max_violation_m, worst + (2.0 - std::sqrt(3.0)) / 64.0 + 1e-12);
}

// An end point on the circle, or one ulp inside, is covered; one ulp outside is not, and the
// uncovered piece is the closed end alone (length about 2.2e-16).
TEST(ExactCoverage, EndPointGrazesByOneUlp) {
  const std::vector<Disk> disks{kUnit};
  EXPECT_TRUE(exact_segment_coverage({0.0, 0.0}, {1.0, 0.0}, disks).covered);
  EXPECT_TRUE(exact_segment_coverage({0.0, 0.0}, {std::nextafter(1.0, 0.0), 0.0}, disks).covered);
  const SegmentCoverage out = exact_segment_coverage({0.0, 0.0}, {std::nextafter(1.0, 2.0), 0.0}, disks);
  EXPECT_FALSE(out.covered);
  ASSERT_EQ(out.uncovered.size(), 1u);
  EXPECT_TRUE(out.uncovered[0].hi_closed);
  EXPECT_FALSE(out.uncovered[0].lo_closed);
  EXPECT_EQ(out.uncovered[0].hi, 1.0);
  EXPECT_NEAR(out.uncovered[0].lo, 1.0, 1e-15);
  EXPECT_LE(out.uncovered_length, 1e-15);
  EXPECT_GE(out.max_violation_m, std::nextafter(1.0, 2.0) - 1.0);
  EXPECT_LE(out.max_violation_m, 1e-15);
}

// Through tangent unit disks with the far end lifted by one ulp: the midpoint (1, e/2) is outside
// both (1 + e^2/4 > 1). With radii one ulp above 1 the disks overlap and the same segment is
// covered (1 + e^2/4 < (1 + 2^-52)^2).
TEST(ExactCoverage, SideGrazesByOneUlpEitherWay) {
  const double lifted = std::nextafter(0.0, 1.0);  // the least subnormal
  const std::vector<Disk> tangent{kUnit, {{2.0, 0.0}, 1.0}};
  const SegmentCoverage out = exact_segment_coverage({0.0, 0.0}, {2.0, lifted}, tangent);
  EXPECT_FALSE(out.covered);
  ASSERT_EQ(out.uncovered.size(), 1u);
  EXPECT_NEAR(out.uncovered[0].lo, 0.5, 1e-15);
  EXPECT_NEAR(out.uncovered[0].hi, 0.5, 1e-15);

  const double r = std::nextafter(1.0, 2.0);
  const std::vector<Disk> overlapping{{{0.0, 0.0}, r}, {{2.0, 0.0}, r}};
  EXPECT_TRUE(exact_segment_coverage({0.0, 0.0}, {2.0, lifted}, overlapping).covered);
  // Parallel to the centre line at y = 2^-26: 1 + 2^-52 < (1 + 2^-52)^2 = 1 + 2^-51 + 2^-104, covered;
  // at y = 2^-25 the point (1, y) has 1 + 2^-50 > 1 + 2^-51 + 2^-104: a gap.
  EXPECT_TRUE(exact_segment_coverage({0.0, std::ldexp(1.0, -26)}, {2.0, std::ldexp(1.0, -26)}, overlapping).covered);
  EXPECT_FALSE(exact_segment_coverage({0.0, std::ldexp(1.0, -25)}, {2.0, std::ldexp(1.0, -25)}, overlapping).covered);
}

// The chord (-3, 4) -> (3, 4) of the circle of radius 5 has both ends on it: covered. One ulp
// further out (y = 4 + 2^-50) both ends are outside and only the middle is covered: two
// pieces, closed at the segment's ends; one ulp further in it is covered.
TEST(ExactCoverage, ChordMovedByOneUlpEitherWay) {
  const std::vector<Disk> disks{{{0.0, 0.0}, 5.0}};
  EXPECT_TRUE(exact_segment_coverage({-3.0, 4.0}, {3.0, 4.0}, disks).covered);
  const double in = std::nextafter(4.0, 0.0);
  EXPECT_TRUE(exact_segment_coverage({-3.0, in}, {3.0, in}, disks).covered);
  const double out = std::nextafter(4.0, 5.0);
  const SegmentCoverage c = exact_segment_coverage({-3.0, out}, {3.0, out}, disks);
  EXPECT_FALSE(c.covered);
  ASSERT_EQ(c.uncovered.size(), 2u);
  EXPECT_TRUE(c.uncovered[0].lo_closed);
  EXPECT_FALSE(c.uncovered[0].hi_closed);
  EXPECT_FALSE(c.uncovered[1].lo_closed);
  EXPECT_TRUE(c.uncovered[1].hi_closed);
  // x^2 <= 25 - (4 + e)^2 = 9 - 8e - e^2: the ends are uncovered over about 4e/3 each.
  EXPECT_LT(c.uncovered_length, 1e-14);
  EXPECT_GT(c.uncovered_length, 0.0);
}

TEST(ExactCoverage, ZeroLengthSegmentAndNoDisks) {
  const std::vector<Disk> disks{kUnit};
  EXPECT_TRUE(exact_segment_coverage({1.0, 0.0}, {1.0, 0.0}, disks).covered);
  const SegmentCoverage out = exact_segment_coverage({2.0, 0.0}, {2.0, 0.0}, disks);
  EXPECT_FALSE(out.covered);
  ASSERT_EQ(out.uncovered.size(), 1u);
  EXPECT_GE(out.max_violation_m, 1.0);
  EXPECT_LE(out.max_violation_m, 1.0 + 1e-15);
  const SegmentCoverage none = exact_segment_coverage({0.0, 0.0}, {1.0, 0.0}, {});
  EXPECT_FALSE(none.covered);
  ASSERT_EQ(none.uncovered.size(), 1u);
  EXPECT_TRUE(std::isinf(none.max_violation_m));
}

// A disk that misses the segment, one containing it, and one that covers only its start.
TEST(ExactCoverage, ContainingAndMissingDisks) {
  const std::vector<Disk> disks{{{10.0, 10.0}, 1.0}, {{0.0, 0.0}, 10.0}};
  EXPECT_TRUE(exact_segment_coverage({-1.0, -1.0}, {3.0, 2.0}, disks).covered);
  // Unit disk, segment (0,0) -> (3,0): covered for t <= 1/3.
  const std::vector<Disk> unit{kUnit};
  const SegmentCoverage c = exact_segment_coverage({0.0, 0.0}, {3.0, 0.0}, unit);
  ASSERT_EQ(c.uncovered.size(), 1u);
  EXPECT_NEAR(c.uncovered[0].lo, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(c.uncovered_length, 2.0, 1e-14);
  EXPECT_GE(c.max_violation_m, 2.0);
  EXPECT_LE(c.max_violation_m, 2.0 + 2.0 / 64.0 + 1e-12);
}

}  // namespace
}  // namespace cellfly::geometry
