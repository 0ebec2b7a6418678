#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/core/paper/alternating_iteration.hpp"

namespace cellfly::core::paper {
namespace {

// Two disks of radius 1 centred at (0,0) and (1.5,0): the straight start-goal segment
// lies in their union, so the optimum is the straight line of length 2.5.
TEST(AlternatingIteration, TwoDisksStraight) {
  SequenceProblem p{{-0.5, 0.0}, {2.0, 0.0}, {{{0.0, 0.0}, 1.0}, {{1.5, 0.0}, 1.0}}};
  const AlternatingResult r = alternate_handovers(p);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.length, 2.5, 1e-12);
  ASSERT_EQ(r.kinds.size(), 1u);
  EXPECT_EQ(r.kinds[0], HandoverKind::NonTurning);
}

// Two unit disks at (0,0) and (1.6,0); start (0,-0.9) and goal (1.6,-0.9) below the
// waist: the straight segment leaves the union at x = 0.8, so the optimum turns at the
// lower lens corner (0.8, -0.6) (x = d/2, h = sqrt(1 - 0.64)). Length 2 sqrt(0.8^2 + 0.3^2).
TEST(AlternatingIteration, TwoDisksTurningAtCorner) {
  SequenceProblem p{{0.0, -0.9}, {1.6, -0.9}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}}};
  const AlternatingResult r = alternate_handovers(p);
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(0.73), 1e-12);
  EXPECT_NEAR(r.points[1].x(), 0.8, 1e-12);
  EXPECT_NEAR(r.points[1].y(), -0.6, 1e-12);
  EXPECT_EQ(r.kinds[0], HandoverKind::Turning);
}

// L-shaped chain of unit disks g1 (0,0), g2 (1.6,0), g3 (1.6,1.6); start (-0.9,0),
// goal (1.6,2.5). By hand: lens corners c12 = (0.8, 0.6) and c23 = (1.0, 0.8); the path
// s -> c12 -> c23 -> t satisfies the KKT condition at both corners (e_prev + e_next is a
// non-negative combination of the two outward normals: (0.164, 0.459) and (0.459, 0.164)),
// and P3(B) is convex, so it is the optimum: 2 sqrt(1.7^2 + 0.6^2) + sqrt(0.2^2 + 0.2^2).
TEST(AlternatingIteration, LChainTurnsAtLensCorners) {
  SequenceProblem p{{-0.9, 0.0}, {1.6, 2.5}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}, {{1.6, 1.6}, 1.0}}};
  const AlternatingResult r = alternate_handovers(p);
  const double expected = 2.0 * std::sqrt(3.25) + std::sqrt(0.08);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.length, expected, 1e-9);
  EXPECT_NEAR(r.points[1].x(), 0.8, 1e-9);
  EXPECT_NEAR(r.points[1].y(), 0.6, 1e-9);
  EXPECT_NEAR(r.points[2].x(), 1.0, 1e-9);
  EXPECT_NEAR(r.points[2].y(), 0.8, 1e-9);
  EXPECT_EQ(r.kinds[0], HandoverKind::Turning);
  EXPECT_EQ(r.kinds[1], HandoverKind::Turning);
}

}  // namespace
}  // namespace cellfly::core::paper
