#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/geometry/certificates.hpp"
#include "geometry/hand_paths.hpp"

namespace cellfly::geometry {
namespace {

using testing::HandPath;

Proposition1Check prop1_at(const HandPath& p, std::size_t n) {
  return certify_proposition1(p.points[n - 1], p.points[n], p.points[n + 1], p.disks[n - 1], p.disks[n]);
}

TEST(Proposition1Certificate, StraightThroughIsNonTurning) {
  const Proposition1Check c = prop1_at(testing::two_disks_straight(), 1);
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.kind, HandoverPointKind::NonTurning);
  EXPECT_EQ(c.segment_distance, 0.0);
  EXPECT_FALSE(c.pinned);
  // The corners are (0.75, +-sqrt(0.4375)); (1,0) is 0.25^2 + 0.4375 = 0.5 squared away.
  EXPECT_NEAR(c.corner_distance, std::sqrt(0.5), 1e-15);
}

TEST(Proposition1Certificate, TurningAtTheLensCorner) {
  const Proposition1Check c = prop1_at(testing::two_disks_turning(), 1);
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.kind, HandoverPointKind::Turning);
  EXPECT_TRUE(c.has_corner);
  EXPECT_LT(c.corner_distance, 1e-15);
  EXPECT_NEAR(c.corner.x(), 0.8, 1e-15);
  EXPECT_NEAR(c.corner.y(), -0.6, 1e-15);
  // The distance of (0.8,-0.6) from the segment y = -0.9 is 0.3.
  EXPECT_NEAR(c.segment_distance, 0.3, 1e-15);
}

TEST(Proposition1Certificate, LChainTurnsAtBothCorners) {
  const HandPath p = testing::l_chain();
  for (std::size_t n = 1; n <= 2; ++n) {
    const Proposition1Check c = prop1_at(p, n);
    EXPECT_TRUE(c.pass) << n;
    EXPECT_EQ(c.kind, HandoverPointKind::Turning) << n;
    EXPECT_LT(c.corner_distance, 1e-15) << n;
  }
}

TEST(Proposition1Certificate, TangentPointIsTheCorner) {
  const Proposition1Check c = prop1_at(testing::tangent_pair(), 1);
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.kind, HandoverPointKind::Turning);
  EXPECT_EQ(c.corner_distance, 0.0);
  EXPECT_EQ(c.corner, Vec2(1.0, 0.0));
}

TEST(Proposition1Certificate, PointMovedOffTheCornerIsNeither) {
  HandPath p = testing::two_disks_turning();
  p.points[1] = {0.8, -0.59};  // inside the lens, 0.01 above the corner
  const Proposition1Check c = prop1_at(p, 1);
  EXPECT_FALSE(c.pass);
  EXPECT_EQ(c.kind, HandoverPointKind::Neither);
  EXPECT_NEAR(c.corner_distance, 0.01, 1e-12);
  EXPECT_NEAR(c.segment_distance, 0.31, 1e-12);
}

TEST(Proposition1Certificate, PointMovedOffTheLineIsNeither) {
  HandPath p = testing::two_disks_straight();
  p.points[1] = {0.75, 1e-6};
  const Proposition1Check c = prop1_at(p, 1);
  EXPECT_FALSE(c.pass);
  EXPECT_NEAR(c.segment_distance, 1e-6, 1e-18);
  // Within the tolerance it is collinear again.
  p.points[1] = {0.75, 1e-9};
  EXPECT_EQ(prop1_at(p, 1).kind, HandoverPointKind::NonTurning);
}

TEST(Proposition1Certificate, CollinearButBeyondTheSegmentIsNotNonTurning) {
  // On the line of its neighbours but outside the segment joining them: a reversal.
  const Proposition1Check c =
      certify_proposition1({-0.5, 0.0}, {1.0, 0.0}, {0.6, 0.0}, {{0.0, 0.0}, 1.0}, {{1.5, 0.0}, 1.0});
  EXPECT_FALSE(c.pass);
  EXPECT_NEAR(c.segment_distance, 0.4, 1e-15);
}

TEST(Proposition1Certificate, PointOnItsNeighbourIsPinned) {
  HandPath p = testing::two_disks_straight();
  const Proposition1Check c = certify_proposition1({0.75, 0.0}, {0.75, 0.0}, p.goal, p.disks[0], p.disks[1]);
  EXPECT_TRUE(c.pass);
  EXPECT_TRUE(c.pinned);
}

}  // namespace
}  // namespace cellfly::geometry
