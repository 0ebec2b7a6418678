#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/geometry/certificates.hpp"
#include "cellfly/geometry/lens.hpp"
#include "cellfly/verify/handover_snap.hpp"
#include "verify/hand_cases.hpp"

namespace cellfly::verify {
namespace {

using testing::HandCase;

HandCase named(const std::string& name) {
  for (const HandCase& c : testing::hand_cases()) {
    if (c.name == name) return c;
  }
  ADD_FAILURE() << "no hand case " << name;
  return {};
}

geometry::PathCertificate certify(const SequenceProblem& p, const std::vector<Vec2>& points) {
  return geometry::certify_path(p.start, p.goal, p.disks, points);
}

// Corner (0.8, -0.6) by hand; a point 3e-7 off it (within 1e-6 R) fails Proposition 1 and
// moves exactly onto the constructed corner, shortening the path.
TEST(HandoverSnap, TurningPointGoesOntoItsCorner) {
  const HandCase c = named("two-disks-corner");
  std::vector<Vec2> points{c.problem.start, {0.8 + 2e-7, -0.6 + 2e-7}, c.problem.goal};
  EXPECT_FALSE(certify(c.problem, points).proposition1.pass);
  const double before = core::polyline_length(points);
  EXPECT_GE(snap_handovers(c.problem, points), 1);
  EXPECT_LT((points[1] - Vec2(0.8, -0.6)).norm(), 1e-15);
  EXPECT_LE(core::polyline_length(points), before);
  EXPECT_NEAR(core::polyline_length(points), c.length, 1e-15);
  EXPECT_TRUE(certify(c.problem, points).pass()) << geometry::describe_failures(certify(c.problem, points));
}

// Straight through two disks: a handover 2e-7 above the segment y = 0 moves onto it.
TEST(HandoverSnap, NonTurningPointGoesOntoItsNeighboursSegment) {
  const HandCase c = named("two-disks-straight");
  std::vector<Vec2> points{c.problem.start, {0.75, 2e-7}, c.problem.goal};
  EXPECT_FALSE(certify(c.problem, points).proposition1.pass);
  snap_handovers(c.problem, points);
  EXPECT_EQ(points[1].y(), 0.0);
  EXPECT_NEAR(points[1].x(), 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(core::polyline_length(points), c.length);
  EXPECT_TRUE(certify(c.problem, points).pass());
}

// The touch of three-disks-zero-leg: u_1 = u_2 on the middle disk's circle 3e-6 rad from its
// lowest point (0, 0.5), the optimum by hand. Proposition 1 does not hold there; the run
// slides along the circle to (0, 0.5) and KKT passes.
TEST(HandoverSnap, SingleArcTouchSlidesToItsMinimiser) {
  const HandCase c = named("three-disks-zero-leg");
  const Vec2 off(std::sin(3e-6), 1.5 - std::cos(3e-6));
  std::vector<Vec2> points{c.problem.start, off, off, c.problem.goal};
  EXPECT_FALSE(certify(c.problem, points).kkt.pass);
  snap_handovers(c.problem, points);
  EXPECT_LT((points[1] - Vec2(0.0, 0.5)).norm(), 1e-12);
  EXPECT_EQ(points[1], points[2]);
  EXPECT_NEAR(core::polyline_length(points), c.length, 1e-14);
  const geometry::PathCertificate cert = certify(c.problem, points);
  EXPECT_TRUE(cert.kkt.pass) << geometry::describe_failures(cert);
  EXPECT_TRUE(cert.inside.pass);
}

// Far from optimal (the wrong corner, and a point in the middle of a lens): nothing is moved
// that would lengthen the path, and every point stays in its lens.
TEST(HandoverSnap, NeverLengthensAndStaysFeasible) {
  for (const HandCase& c : testing::hand_cases()) {
    std::vector<Vec2> points = c.optimal_path;
    for (std::size_t n = 1; n + 1 < points.size(); ++n) {
      const geometry::Lens lens{c.problem.disks[n - 1], c.problem.disks[n]};
      const auto corners = lens.corners();
      points[n] = corners.count == 2 ? corners.points[1] : points[n];
    }
    const double before = core::polyline_length(points);
    snap_handovers(c.problem, points);
    EXPECT_LE(core::polyline_length(points), before * (1 + 1e-15)) << c.name;
    EXPECT_TRUE(certify(c.problem, points).inside.pass) << c.name;
  }
}

TEST(HandoverSnap, MalformedPathsAreLeftAlone) {
  const HandCase c = named("two-disks-corner");
  std::vector<Vec2> two{c.problem.start, c.problem.goal};
  EXPECT_EQ(snap_handovers(c.problem, two), 0);
  EXPECT_EQ(two.front(), c.problem.start);
}

}  // namespace
}  // namespace cellfly::verify
