#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cellfly/geometry/certificates.hpp"

namespace cellfly::geometry {
namespace {

const CertificateTolerance kExact{0.0, 0.0, 0.0};
const Disk kUnit{{0.0, 0.0}, 1.0};

TEST(DiskCertificate, ExactlyOnTheCircle) {
  const DiskCheck c = certify_in_disk({3.0, 4.0}, {{0.0, 0.0}, 5.0}, kExact);
  EXPECT_TRUE(c.pass);
  EXPECT_TRUE(c.exactly_inside);
  EXPECT_EQ(c.excess, 0.0);
  const DiskCheck above = certify_in_disk({3.0, std::nextafter(4.0, 5.0)}, {{0.0, 0.0}, 5.0}, kExact);
  EXPECT_FALSE(above.pass);
  EXPECT_FALSE(above.exactly_inside);
  EXPECT_GT(above.excess, 0.0);
}

// Points whose double-rounded x^2 + y^2 is exactly 1; their exact values (from rationals)
// are 1 - 9.4e-18 (inside) and 1 + 3.2e-17 (outside), and the doubles nearest (0.6, 0.8)
// give 1 + 4.4e-17.
TEST(DiskCertificate, DecidesWhereDoubleArithmeticCannot) {
  const Vec2 inside{0.9778096364079915, 0.20949538168578213};
  const Vec2 outside{0.7121589026612747, 0.7020183027245722};
  const Vec2 nearest{0.6, 0.8};
  for (const Vec2& p : {inside, outside, nearest}) ASSERT_EQ(p.x() * p.x() + p.y() * p.y(), 1.0);
  EXPECT_TRUE(certify_in_disk(inside, kUnit, kExact).pass);
  EXPECT_FALSE(certify_in_disk(outside, kUnit, kExact).pass);
  EXPECT_FALSE(certify_in_disk(nearest, kUnit, kExact).pass);
  // With the default tolerance (2e-9 for R = 1) all three are in.
  for (const Vec2& p : {inside, outside, nearest}) EXPECT_TRUE(certify_in_disk(p, kUnit).pass);
}

TEST(DiskCertificate, ToleranceIsRelativeToTheRadiusPlusAbsolute) {
  const Disk d{{0.0, 0.0}, 1000.0};
  const DiskCheck c = certify_in_disk({1000.0 + 0.9e-6, 0.0}, d);
  EXPECT_DOUBLE_EQ(c.tolerance, 1e-6 + 1e-9);
  EXPECT_TRUE(c.pass);
  const DiskCheck out = certify_in_disk({1000.0 + 1.1e-6, 0.0}, d);
  EXPECT_FALSE(out.pass);
  EXPECT_NEAR(out.excess, 1.1e-6, 1e-12);
}

TEST(SegmentCertificate, BothEndsMustBeIn) {
  EXPECT_TRUE(certify_segment_in_disk({-1.0, 0.0}, {0.0, 1.0}, kUnit).pass);
  const SegmentCheck s = certify_segment_in_disk({-1.0, 0.0}, {0.0, 1.25}, kUnit);
  EXPECT_FALSE(s.pass);
  EXPECT_TRUE(s.from.pass);
  EXPECT_FALSE(s.to.pass);
  EXPECT_DOUBLE_EQ(s.distance, 0.25);
}

// Lens of unit disks at (0,0) and (1.5,0): x in [0.5, 1], corners (0.75, +-sqrt(0.4375)).
class LensCertificate : public ::testing::Test {
 protected:
  const Disk a_{{0.0, 0.0}, 1.0};
  const Disk b_{{1.5, 0.0}, 1.0};
  const double corner_y_ = std::sqrt(1.0 - 0.75 * 0.75);
};

TEST_F(LensCertificate, InsideHasDistanceZero) {
  const LensCheck c = certify_in_lens({0.75, 0.3}, a_, b_);
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.distance, 0.0);
  EXPECT_TRUE(c.a.exactly_inside);
  EXPECT_TRUE(c.b.exactly_inside);
}

TEST_F(LensCertificate, NearestPointOnAnArc) {
  // (3,0): the projection (1,0) onto circle a lies in disk b: distance 2.
  const LensCheck c = certify_in_lens({3.0, 0.0}, a_, b_);
  EXPECT_FALSE(c.pass);
  EXPECT_DOUBLE_EQ(c.distance, 2.0);
  // In disk a but outside disk b: (0.2, 0) -> projection (0.5, 0) onto circle b.
  EXPECT_NEAR(certify_in_lens({0.2, 0.0}, a_, b_).distance, 0.3, 1e-15);
}

TEST_F(LensCertificate, NearestPointAtACorner) {
  // (0.75, 0.7) is outside both disks and both projections miss the other disk.
  const LensCheck c = certify_in_lens({0.75, 0.7}, a_, b_);
  EXPECT_FALSE(c.pass);
  EXPECT_NEAR(c.distance, 0.7 - corner_y_, 1e-15);
  EXPECT_NEAR(certify_in_lens({0.75, 1.0}, a_, b_).distance, 1.0 - corner_y_, 1e-15);
}

TEST_F(LensCertificate, JustOutsideWithinTolerance) {
  const LensCheck c = certify_in_lens({0.5 - 1e-9, 0.0}, a_, b_);
  EXPECT_TRUE(c.pass);
  EXPECT_NEAR(c.distance, 1e-9, 1e-15);
  EXPECT_FALSE(certify_in_lens({0.5 - 1e-9, 0.0}, a_, b_, kExact).pass);
}

TEST(LensCertificateDegenerate, TangentRegionIsOnePoint) {
  const Disk a{{0.0, 0.0}, 1.0};
  const Disk b{{2.0, 0.0}, 1.0};
  EXPECT_TRUE(certify_in_lens({1.0, 0.0}, a, b, kExact).pass);
  const LensCheck off = certify_in_lens({1.0, 1e-3}, a, b);
  EXPECT_FALSE(off.pass);
  EXPECT_NEAR(off.distance, 1e-3, 1e-15);
}

TEST(LensCertificateDegenerate, NearTangentRegionIsTheGapMidpoint) {
  const Disk a{{0.0, 0.0}, 1.0};
  const Disk b{{2.0 + 1e-9, 0.0}, 1.0};
  const LensCheck mid = certify_in_lens({1.0 + 0.5e-9, 0.0}, a, b);
  EXPECT_TRUE(mid.pass);
  EXPECT_LT(mid.distance, 1e-15);
  // On circle a, half the gap from the midpoint: within the 2e-9 tolerance.
  EXPECT_NEAR(certify_in_lens({1.0, 0.0}, a, b).distance, 0.5e-9, 1e-15);
}

TEST(LensCertificateDegenerate, NestedRegionIsTheSmallerDisk) {
  const Disk big{{0.0, 0.0}, 3.0};
  const Disk small{{0.5, 0.0}, 1.0};
  EXPECT_TRUE(certify_in_lens({1.5, 0.0}, big, small).pass);
  EXPECT_DOUBLE_EQ(certify_in_lens({2.5, 0.0}, big, small).distance, 1.0);
  EXPECT_DOUBLE_EQ(certify_in_lens({2.5, 0.0}, small, big).distance, 1.0);
}

TEST(LensCertificateDegenerate, EmptyRegion) {
  const LensCheck c = certify_in_lens({1.0, 0.0}, {{0.0, 0.0}, 1.0}, {{3.0, 0.0}, 1.0});
  EXPECT_FALSE(c.pass);
  EXPECT_EQ(c.distance, std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace cellfly::geometry
