#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/geometry/certificates.hpp"

namespace cellfly::geometry {
namespace {

const CertificateTolerance kExact{0.0, 0.0, 0.0};

TEST(HandoverRegionCertificate, CrossingDisksOverlap) {
  const RegionCheck r = certify_handover_region({{0.0, 0.0}, 1.0}, {{1.5, 0.0}, 1.0});
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.relation, CircleRelation::Crossing);
  EXPECT_FALSE(r.tangent);
  EXPECT_DOUBLE_EQ(r.centre_distance, 1.5);
  EXPECT_DOUBLE_EQ(r.gap, -0.5);
  EXPECT_DOUBLE_EQ(r.tolerance, 1e-9 * 1.0 + 1e-9);
}

TEST(HandoverRegionCertificate, TouchingDisksAreTangentEvenWithZeroTolerance) {
  const RegionCheck r = certify_handover_region({{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}, kExact);
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.relation, CircleRelation::ExternalTangent);
  EXPECT_TRUE(r.tangent);
  EXPECT_FALSE(r.near_tangent);
  EXPECT_EQ(r.gap, 0.0);
  EXPECT_STREQ(to_string(r.relation), "external-tangent");
}

// At km scale: R = 500 with centres exactly 1000 apart touch; one ulp further they do not.
TEST(HandoverRegionCertificate, TangencyIsDecidedToTheUlp) {
  const Disk a{{0.0, 0.0}, 500.0};
  const double d = 1000.0;
  EXPECT_EQ(certify_handover_region(a, {{d, 0.0}, 500.0}, kExact).relation, CircleRelation::ExternalTangent);
  const RegionCheck apart = certify_handover_region(a, {{std::nextafter(d, 2000.0), 0.0}, 500.0}, kExact);
  EXPECT_EQ(apart.relation, CircleRelation::Separate);
  EXPECT_FALSE(apart.pass);
  EXPECT_GT(apart.gap, 0.0);
  const RegionCheck closer = certify_handover_region(a, {{std::nextafter(d, 0.0), 0.0}, 500.0}, kExact);
  EXPECT_EQ(closer.relation, CircleRelation::Crossing);
  EXPECT_TRUE(closer.pass);
}

// In double arithmetic 1.2^2 + 1.6^2 rounds to exactly 4, but the doubles nearest 1.2 and 1.6
// give |c|^2 = 4 + 1.78e-16 (checked with rationals): the unit disks are apart by ~4.4e-17.
TEST(HandoverRegionCertificate, DecidesWhereDoubleArithmeticSaysTangent) {
  ASSERT_EQ(1.2 * 1.2 + 1.6 * 1.6, 4.0);
  const Disk a{{0.0, 0.0}, 1.0};
  const Disk b{{1.2, 1.6}, 1.0};
  const RegionCheck exact = certify_handover_region(a, b, kExact);
  EXPECT_EQ(exact.relation, CircleRelation::Separate);
  EXPECT_FALSE(exact.pass);
  const RegionCheck tolerant = certify_handover_region(a, b);
  EXPECT_EQ(tolerant.relation, CircleRelation::Separate);
  EXPECT_TRUE(tolerant.pass);
  EXPECT_TRUE(tolerant.near_tangent);
  EXPECT_LT(tolerant.gap, 1e-15);
}

TEST(HandoverRegionCertificate, DisksApartByMoreThanTheToleranceFail) {
  const RegionCheck r = certify_handover_region({{0.0, 0.0}, 1.0}, {{2.001, 0.0}, 1.0});
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.relation, CircleRelation::Separate);
  EXPECT_NEAR(r.gap, 0.001, 1e-15);
}

TEST(HandoverRegionCertificate, ContainedDisks) {
  const RegionCheck touching = certify_handover_region({{0.0, 0.0}, 2.0}, {{1.0, 0.0}, 1.0}, kExact);
  EXPECT_EQ(touching.relation, CircleRelation::InternalTangent);
  EXPECT_TRUE(touching.tangent);
  EXPECT_TRUE(touching.pass);
  const RegionCheck nested = certify_handover_region({{0.0, 0.0}, 3.0}, {{0.5, 0.0}, 1.0});
  EXPECT_EQ(nested.relation, CircleRelation::Nested);
  EXPECT_TRUE(nested.pass);
  const RegionCheck same = certify_handover_region({{1.0, 2.0}, 3.0}, {{1.0, 2.0}, 3.0});
  EXPECT_EQ(same.relation, CircleRelation::Coincident);
  EXPECT_TRUE(same.pass);
}

}  // namespace
}  // namespace cellfly::geometry
