#include <gtest/gtest.h>

#include <stdexcept>

#include "cellfly/geometry/certificates.hpp"
#include "geometry/hand_paths.hpp"

namespace cellfly::geometry {
namespace {

using testing::HandPath;

PathCertificate certify(const HandPath& p, const CertificateTolerance& tol = {}) {
  return certify_path(p.start, p.goal, p.disks, p.points, tol);
}

void expect_all_pass(const HandPath& p) {
  const PathCertificate c = certify(p);
  EXPECT_TRUE(c.pass()) << describe_failures(c);
  EXPECT_TRUE(c.endpoints);
  EXPECT_TRUE(c.handover_regions.pass);
  EXPECT_TRUE(c.inside.pass);
  EXPECT_TRUE(c.proposition1.pass);
  EXPECT_TRUE(c.kkt.pass);
  EXPECT_EQ(c.regions.size(), p.disks.size() - 1);
  EXPECT_EQ(c.legs.size(), p.disks.size());
  EXPECT_EQ(c.points.size(), p.disks.size() - 1);
  EXPECT_EQ(describe_failures(c), "");
}

TEST(PathCertificate, HandSolvedPathsPass) {
  expect_all_pass(testing::two_disks_straight());
  expect_all_pass(testing::two_disks_turning());
  expect_all_pass(testing::l_chain());
  expect_all_pass(testing::tangent_pair());
  expect_all_pass(testing::three_disks_merged());
}

TEST(PathCertificate, KindsOfTheHandSolvedPaths) {
  EXPECT_EQ(certify(testing::two_disks_straight()).points[0].proposition1.kind, HandoverPointKind::NonTurning);
  const PathCertificate l = certify(testing::l_chain());
  EXPECT_EQ(l.points[0].proposition1.kind, HandoverPointKind::Turning);
  EXPECT_EQ(l.points[1].proposition1.kind, HandoverPointKind::Turning);
  EXPECT_EQ(l.points[1].group_first, 2);
  EXPECT_EQ(l.points[1].group_last, 2);
  const PathCertificate t = certify(testing::tangent_pair());
  EXPECT_TRUE(t.regions[0].tangent);
  EXPECT_TRUE(t.points[0].kkt.vacuous);
}

TEST(PathCertificate, ZeroLengthLegMergesTheHandoverPoints) {
  const PathCertificate c = certify(testing::three_disks_merged());
  ASSERT_TRUE(c.pass()) << describe_failures(c);
  for (const HandoverPointCertificate& p : c.points) {
    EXPECT_EQ(p.group_first, 1);
    EXPECT_EQ(p.group_last, 2);
    EXPECT_EQ(p.proposition1.kind, HandoverPointKind::Turning);
    // Normals of D1 and D2 at w (w is on both circles); D3 is inactive at w.
    EXPECT_EQ(p.kkt.active_normals, 2);
  }
}

TEST(PathCertificate, NearlyZeroLegIsMergedToo) {
  HandPath p = testing::three_disks_merged();
  p.points[2] += Vec2(1e-12, -1e-12);
  const PathCertificate c = certify(p);
  EXPECT_TRUE(c.pass()) << describe_failures(c);
  EXPECT_EQ(c.points[0].group_last, 2);
}

// The merged point with a goal that pulls it outside the normal cone of D1 ∩ D2 at w:
// e_next = (-0.5,1)/|.| gives e_prev + e_next at 158 degrees, beyond the normal (-0.8,0.6)
// at 143.1 degrees; the distance is |v x n| / |n| for that normal.
TEST(PathCertificate, MergedPointViolatingKkt) {
  HandPath p = testing::three_disks_merged();
  p.goal = p.points[3] = {0.3, 1.6};
  const PathCertificate c = certify(p);
  EXPECT_TRUE(c.inside.pass) << describe_failures(c);
  EXPECT_TRUE(c.proposition1.pass);
  EXPECT_FALSE(c.kkt.pass);
  EXPECT_EQ(c.kkt.first_failure, 1);
  EXPECT_EQ(c.kkt.failures, 2);
  const Vec2 w = p.points[1];
  const Vec2 v = (p.points[0] - w).normalized() + (p.goal - w).normalized();
  const Vec2 n(-0.8, 0.6);
  EXPECT_NEAR(c.points[0].kkt.cone_distance, std::abs(cross(v, n)) / n.norm(), 1e-9);
}

TEST(PathCertificate, HandoverOnTheStartIsPinned) {
  HandPath p = testing::two_disks_straight();
  p.start = p.points[0] = p.points[1] = {0.75, 0.0};
  const PathCertificate c = certify(p);
  EXPECT_TRUE(c.pass()) << describe_failures(c);
  EXPECT_TRUE(c.points[0].proposition1.pinned);
  EXPECT_TRUE(c.points[0].kkt.vacuous);
  EXPECT_EQ(c.points[0].group_first, 0);
}

// The optimum of the hand case three-disks-zero-leg (tests/verify/hand_cases.hpp): u_1 = u_2 =
// (0, 0.5), the lowest point of the middle disk, on its circle only. Point by point, as the
// paper states it, Proposition 1 holds (each point is in line with its coincident neighbour);
// taken as one point between s and t the run is neither collinear nor at a corner, so the
// proposition does not locate the bend. KKT does.
TEST(PathCertificate, CoincidentRunHoldsProposition1WithoutLocatingItsBend) {
  const std::vector<Disk> disks{{{-1.0, 0.0}, 1.2}, {{0.0, 1.5}, 1.0}, {{1.0, 0.0}, 1.2}};
  const std::vector<Vec2> points{{-2.0, 0.0}, {0.0, 0.5}, {0.0, 0.5}, {2.0, 0.0}};
  const PathCertificate c = certify_path(points.front(), points.back(), disks, points);
  EXPECT_TRUE(c.pass()) << describe_failures(c);
  for (const HandoverPointCertificate& p : c.points) {
    EXPECT_TRUE(p.proposition1.pass);
    EXPECT_TRUE(p.proposition1.coincident);
    EXPECT_FALSE(p.proposition1.locates_bend);
  }
  EXPECT_FALSE(c.proposition1_bend.pass);
  EXPECT_EQ(c.proposition1_bend.failures, 2);
  EXPECT_TRUE(c.kkt.pass);
}

TEST(PathCertificate, PointMovedOffTheCorner) {
  HandPath p = testing::l_chain();
  p.points[2] = {1.01, 0.8};  // inside lens 2, 0.01 from its corner
  const PathCertificate c = certify(p);
  EXPECT_TRUE(c.inside.pass) << describe_failures(c);
  EXPECT_FALSE(c.proposition1.pass);
  EXPECT_EQ(c.proposition1.first_failure, 2);
  EXPECT_EQ(c.proposition1.failures, 1);
  EXPECT_EQ(c.points[1].proposition1.kind, HandoverPointKind::Neither);
  EXPECT_FALSE(c.kkt.pass);
  EXPECT_NE(describe_failures(c).find("u_2: neither turning nor non-turning"), std::string::npos);
}

TEST(PathCertificate, PointMovedOffTheLine) {
  HandPath p = testing::two_disks_straight();
  p.points[1] = {0.8, 0.01};
  const PathCertificate c = certify(p);
  EXPECT_TRUE(c.inside.pass);
  EXPECT_FALSE(c.proposition1.pass);
  EXPECT_FALSE(c.kkt.pass);
  EXPECT_NEAR(c.points[0].proposition1.segment_distance, 0.01, 1e-15);
}

TEST(PathCertificate, PointOutOfTheLens) {
  HandPath p = testing::two_disks_turning();
  p.points[1] = {0.8, -0.61};  // 0.01 below the lower corner
  const PathCertificate c = certify(p);
  EXPECT_FALSE(c.inside.pass);
  EXPECT_EQ(c.inside.first_failure, 1);
  EXPECT_FALSE(c.points[0].inside.pass);
  EXPECT_NEAR(c.points[0].inside.distance, 0.01, 1e-12);
  EXPECT_FALSE(c.points[0].kkt.feasible);
  // Both legs end outside their disks.
  EXPECT_FALSE(c.legs[0].pass);
  EXPECT_FALSE(c.legs[1].pass);
}

TEST(PathCertificate, WrongCornerFailsOnlyKkt) {
  HandPath p = testing::l_chain();
  p.points[1] = {0.8, -0.6};
  const PathCertificate c = certify(p);
  EXPECT_TRUE(c.handover_regions.pass);
  EXPECT_TRUE(c.inside.pass);
  EXPECT_TRUE(c.proposition1.pass);
  EXPECT_FALSE(c.kkt.pass);
  EXPECT_EQ(c.kkt.first_failure, 1);
}

TEST(PathCertificate, SeparatedDisksFailTheRegionCertificate) {
  HandPath p = testing::tangent_pair();
  p.disks[1].center.x() = 2.01;
  const PathCertificate c = certify(p);
  EXPECT_FALSE(c.handover_regions.pass);
  EXPECT_EQ(c.handover_regions.first_failure, 1);
  EXPECT_FALSE(c.inside.pass);
}

TEST(PathCertificate, EndpointsMustMatch) {
  HandPath p = testing::two_disks_straight();
  p.points[0] = {-0.4, 0.0};
  const PathCertificate c = certify(p);
  EXPECT_FALSE(c.endpoints);
  EXPECT_FALSE(c.pass());
}

TEST(PathCertificate, MalformedInputThrows) {
  const HandPath p = testing::two_disks_straight();
  EXPECT_THROW(certify_path(p.start, p.goal, {}, p.points), std::invalid_argument);
  EXPECT_THROW(certify_path(p.start, p.goal, p.disks, {p.start, p.goal}), std::invalid_argument);
  std::vector<Disk> bad = p.disks;
  bad[1].radius = 0.0;
  EXPECT_THROW(certify_path(p.start, p.goal, bad, p.points), std::invalid_argument);
  std::vector<Vec2> nan_points = p.points;
  nan_points[1].x() = std::nan("");
  EXPECT_THROW(certify_path(p.start, p.goal, p.disks, nan_points), std::invalid_argument);
  CertificateTolerance negative;
  negative.relative = -1.0;
  EXPECT_THROW(certify_path(p.start, p.goal, p.disks, p.points, negative), std::invalid_argument);
}

}  // namespace
}  // namespace cellfly::geometry
