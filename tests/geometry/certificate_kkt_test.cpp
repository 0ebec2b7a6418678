#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/geometry/certificates.hpp"
#include "geometry/hand_paths.hpp"

namespace cellfly::geometry {
namespace {

using testing::HandPath;

KktCheck kkt_at(const HandPath& p, std::size_t n) {
  return certify_kkt(p.points[n - 1], p.points[n], p.points[n + 1], p.disks[n - 1], p.disks[n]);
}

Vec2 unit(const Vec2& v) { return v / v.norm(); }

// Distance of v from the cone of g1, g2 when v lies outside it, beyond g's side: |v x g| / |g|.
double ray_distance(const Vec2& v, const Vec2& g) { return std::abs(cross(v, g)) / g.norm(); }

TEST(KktCertificate, StraightThroughIsCollinear) {
  const KktCheck c = kkt_at(testing::two_disks_straight(), 1);
  EXPECT_TRUE(c.pass);
  EXPECT_TRUE(c.feasible);
  EXPECT_EQ(c.active_normals, 1);  // (1,0) is on circle a
  EXPECT_LT(c.bend, 1e-15);
  EXPECT_LT(c.cone_distance, 1e-15);
}

// At (0.8,-0.6): e_prev + e_next = (0, -0.6/sqrt(0.73)) = k (n_a + n_b) with
// n_a = (0.8,-0.6), n_b = (-0.8,-0.6): inside the cone.
TEST(KktCertificate, TurningCornerIsSupportedByBothNormals) {
  const KktCheck c = kkt_at(testing::two_disks_turning(), 1);
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.active_normals, 2);
  EXPECT_NEAR(c.bend, 0.6 / std::sqrt(0.73), 1e-15);
  EXPECT_EQ(c.cone_distance, 0.0);
}

TEST(KktCertificate, LChainCornersAreSupported) {
  const HandPath p = testing::l_chain();
  for (std::size_t n = 1; n <= 2; ++n) {
    const KktCheck c = kkt_at(p, n);
    EXPECT_TRUE(c.pass) << n;
    EXPECT_EQ(c.active_normals, 2) << n;
    EXPECT_EQ(c.cone_distance, 0.0) << n;
  }
}

// Turning at the wrong corner: (0.8,-0.6) of lens 1 of the L-chain, towards (1,0.8). Both
// legs still lie in their disks, and it is a corner (Proposition 1 holds), but e_prev + e_next
// points up while the normal cone at the lower corner opens downwards.
TEST(KktCertificate, WrongCornerViolatesTheSignCondition) {
  HandPath p = testing::l_chain();
  p.points[1] = {0.8, -0.6};
  EXPECT_TRUE(certify_proposition1(p.points[0], p.points[1], p.points[2], p.disks[0], p.disks[1]).pass);
  const KktCheck c = kkt_at(p, 1);
  EXPECT_TRUE(c.feasible);
  EXPECT_FALSE(c.pass);
  EXPECT_EQ(c.active_normals, 2);
  const Vec2 v = unit(p.points[0] - p.points[1]) + unit(p.points[2] - p.points[1]);
  // v = (-0.80, 1.32): v . n <= 0 for both normals (0.8,-0.6), (-0.8,-0.6): nearest is the apex.
  EXPECT_NEAR(c.cone_distance, v.norm(), 1e-12);
}

TEST(KktCertificate, InteriorBendViolatesIt) {
  HandPath p = testing::two_disks_turning();
  p.points[1] = {0.8, -0.59};
  const KktCheck c = kkt_at(p, 1);
  EXPECT_FALSE(c.pass);
  EXPECT_EQ(c.active_normals, 0);
  const Vec2 v = unit(p.points[0] - p.points[1]) + unit(p.points[2] - p.points[1]);
  EXPECT_NEAR(c.cone_distance, v.norm(), 1e-12);
  EXPECT_NEAR(c.bend, v.norm(), 1e-12);
}

// On the arc of a = unit disk at the origin (b = unit disk at (0,0.5) contains the top of a):
// neighbours (-1,2) and (1,2) give e_prev + e_next = (0, sqrt 2), along a's outward normal (0,1).
// Tilting one neighbour moves it off the ray.
TEST(KktCertificate, ArcPointSupportedByItsNormal) {
  const Disk a{{0.0, 0.0}, 1.0};
  const Disk b{{0.0, 0.5}, 1.0};
  const KktCheck c = certify_kkt({-1.0, 2.0}, {0.0, 1.0}, {1.0, 2.0}, a, b);
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.active_normals, 1);
  EXPECT_NEAR(c.bend, std::sqrt(2.0), 1e-15);
  EXPECT_LT(c.cone_distance, 1e-15);

  const KktCheck tilted = certify_kkt({-1.0, 2.0}, {0.0, 1.0}, {2.0, 2.0}, a, b);
  EXPECT_FALSE(tilted.pass);
  const Vec2 v = unit(Vec2(-1.0, 1.0)) + unit(Vec2(2.0, 1.0));
  EXPECT_NEAR(tilted.cone_distance, ray_distance(v, Vec2(0.0, 1.0)), 1e-15);
}

TEST(KktCertificate, TangentPointIsVacuous) {
  const KktCheck c = kkt_at(testing::tangent_pair(), 1);
  EXPECT_TRUE(c.pass);
  EXPECT_TRUE(c.vacuous);
}

TEST(KktCertificate, InfeasiblePointFails) {
  HandPath p = testing::tangent_pair();
  p.points[1] = {1.0, 1e-6};
  const KktCheck c = kkt_at(p, 1);
  EXPECT_FALSE(c.feasible);
  EXPECT_FALSE(c.pass);
}

TEST(KktCertificate, DirectionToleranceIsHonoured) {
  HandPath p = testing::two_disks_straight();
  p.points[1] = {0.75, 1e-9};  // bend of about 1e-9 (1/1.25 + 1/1.25) = 1.6e-9
  EXPECT_TRUE(kkt_at(p, 1).pass);
  CertificateTolerance strict;
  strict.direction = 1e-10;
  EXPECT_FALSE(certify_kkt(p.points[0], p.points[1], p.points[2], p.disks[0], p.disks[1], strict).pass);
}

}  // namespace
}  // namespace cellfly::geometry
