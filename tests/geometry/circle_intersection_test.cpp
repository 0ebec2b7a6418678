#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/geometry/circle_intersection.hpp"

namespace cellfly::geometry {
namespace {

// Unit circles at (0,0) and (1.6,0): x = 0.8, h = sqrt(1 - 0.64) = 0.6.
TEST(CircleIntersection, CrossingPointsByHand) {
  const CircleIntersection r = intersect_circles({{0, 0}, 1.0}, {{1.6, 0}, 1.0});
  ASSERT_EQ(r.relation, CircleRelation::Crossing);
  ASSERT_EQ(r.count, 2);
  EXPECT_NEAR(r.points[0].x(), 0.8, 1e-15);
  EXPECT_NEAR(r.points[0].y(), 0.6, 1e-15);  // left of the directed centre line
  EXPECT_NEAR(r.points[1].y(), -0.6, 1e-15);
}

// Radii 3 and 4 with centres 5 apart: the 3-4-5 triangle puts the crossing at
// x = (25 + 9 - 16) / 10 = 1.8, h = sqrt(9 - 3.24) = 2.4.
TEST(CircleIntersection, UnequalRadii) {
  const CircleIntersection r = intersect_circles({{0, 0}, 3.0}, {{5, 0}, 4.0});
  ASSERT_EQ(r.count, 2);
  EXPECT_NEAR(r.points[0].x(), 1.8, 1e-14);
  EXPECT_NEAR(r.points[0].y(), 2.4, 1e-14);
}

TEST(CircleIntersection, TangentExternal) {
  const CircleIntersection r = intersect_circles({{0, 0}, 1.0}, {{2, 0}, 1.0});
  ASSERT_EQ(r.relation, CircleRelation::ExternalTangent);
  ASSERT_EQ(r.count, 1);
  EXPECT_NEAR(r.points[0].x(), 1.0, 1e-15);
  EXPECT_NEAR(r.points[0].y(), 0.0, 1e-15);
}

TEST(CircleIntersection, TangentInternal) {
  const CircleIntersection r = intersect_circles({{0, 0}, 2.0}, {{1, 0}, 1.0});
  ASSERT_EQ(r.relation, CircleRelation::InternalTangent);
  EXPECT_NEAR(r.points[0].x(), 2.0, 1e-15);
  const CircleIntersection s = intersect_circles({{1, 0}, 1.0}, {{0, 0}, 2.0});
  ASSERT_EQ(s.relation, CircleRelation::InternalTangent);
  EXPECT_NEAR(s.points[0].x(), 2.0, 1e-15);
}

TEST(CircleIntersection, SeparateNestedCoincident) {
  EXPECT_EQ(intersect_circles({{0, 0}, 1.0}, {{3, 0}, 1.0}).relation, CircleRelation::Separate);
  EXPECT_EQ(intersect_circles({{0, 0}, 3.0}, {{0.5, 0}, 1.0}).relation, CircleRelation::Nested);
  EXPECT_EQ(intersect_circles({{0, 0}, 1.0}, {{0, 0}, 1.0}).relation, CircleRelation::Coincident);
  EXPECT_EQ(intersect_circles({{0, 0}, 1.0}, {{3, 0}, 1.0}).count, 0);
}

}  // namespace
}  // namespace cellfly::geometry
