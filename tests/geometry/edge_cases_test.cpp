#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "cellfly/geometry/circle_intersection.hpp"
#include "cellfly/geometry/lens.hpp"
#include "cellfly/geometry/segment_disk.hpp"

// Degenerate configurations of the primitives, each against a hand-computed answer.
// docs/numerics.md says which way each decision within tolerance goes.

namespace cellfly::geometry {
namespace {

constexpr double kTight = 1e-12;

TEST(TangentDisks, ExternalTangencyIsOnePoint) {
  const Disk a{{0, 0}, 1};
  const Disk b{{2, 0}, 1};
  EXPECT_TRUE(disks_overlap(a, b));
  const CircleIntersection x = intersect_circles(a, b);
  EXPECT_EQ(x.relation, CircleRelation::ExternalTangent);
  ASSERT_EQ(x.count, 1);
  EXPECT_NEAR(x.points[0].x(), 1.0, kTight);
  EXPECT_NEAR(x.points[0].y(), 0.0, kTight);
  const Lens lens{a, b};
  EXPECT_FALSE(lens.empty());
  EXPECT_TRUE(lens.contains({1, 0}));
  // The radial slack (2e-9 m) makes the one-point lens a sliver of half-height
  // sqrt(2 R slack) = 6.3e-5 m around the tangent point: (1, 5e-5) is in, (1, 1e-4) is out.
  EXPECT_TRUE(lens.contains({1, 5e-5}));
  EXPECT_FALSE(lens.contains({1, 1e-4}));
  // Any linear function is minimised over a one-point lens at that point.
  for (const Vec2& c : {Vec2(0, 1), Vec2(1, 0), Vec2(-1, -1), Vec2(0.3, -2)}) {
    const Vec2 m = lens.minimise_linear(c);
    EXPECT_NEAR(m.x(), 1.0, 1e-9) << c.transpose();
    EXPECT_NEAR(m.y(), 0.0, 1e-9) << c.transpose();
  }
  // The centre line meets the lens at the tangent point only.
  const Lens::CentreLineEnds ends = lens.centre_line_ends({1, 0});
  EXPECT_NEAR((ends.on_a - Vec2(1, 0)).norm(), 0.0, kTight);
  EXPECT_NEAR((ends.on_b - Vec2(1, 0)).norm(), 0.0, kTight);
  // A segment through the tangent point clips to (about) the one parameter s = 1/2.
  const auto clip = lens.clip({-0.5, 0}, {2.5, 0});
  ASSERT_TRUE(clip.has_value());
  EXPECT_NEAR(clip->lo, 0.5, 1e-9);
  EXPECT_NEAR(clip->hi, 0.5, 1e-9);
  // A parallel segment 1e-4 above misses it.
  EXPECT_FALSE(lens.clip({-0.5, 1e-4}, {2.5, 1e-4}).has_value());
}

// Within the tolerance the two disks are tangent, beyond it apart; overlap and intersection
// agree on both sides.
TEST(TangentDisks, GapDecidedByTheToleranceConsistently) {
  const Disk a{{0, 0}, 1};
  const double tol = slack(1.0) + slack(1.0);  // 4e-9 m
  const Disk near{{2.0 + 0.5 * tol, 0}, 1};
  const Disk far{{2.0 + 2.0 * tol, 0}, 1};
  EXPECT_TRUE(disks_overlap(a, near));
  EXPECT_EQ(intersect_circles(a, near).relation, CircleRelation::ExternalTangent);
  EXPECT_NEAR(intersect_circles(a, near).points[0].x(), 1.0 + 0.25 * tol, kTight);
  EXPECT_FALSE(disks_overlap(a, far));
  EXPECT_EQ(intersect_circles(a, far).relation, CircleRelation::Separate);
  EXPECT_TRUE(Lens({a, far}).empty());
}

TEST(TangentDisks, InternalTangencyEitherOrder) {
  const Disk big{{0, 0}, 2};
  const Disk small{{1, 0}, 1};
  for (const auto& [a, b] : {std::pair{big, small}, std::pair{small, big}}) {
    const CircleIntersection x = intersect_circles(a, b);
    EXPECT_EQ(x.relation, CircleRelation::InternalTangent);
    ASSERT_EQ(x.count, 1);
    EXPECT_NEAR(x.points[0].x(), 2.0, kTight);
    EXPECT_NEAR(x.points[0].y(), 0.0, kTight);
  }
}

TEST(NestedDisks, LensIsTheSmallDisk) {
  const Disk big{{0, 0}, 10};
  const Disk small{{3, 0}, 1};
  EXPECT_EQ(intersect_circles(big, small).relation, CircleRelation::Nested);
  EXPECT_EQ(intersect_circles(small, big).count, 0);
  const Lens lens{big, small};
  EXPECT_TRUE(lens.contains({3.9, 0}));
  EXPECT_FALSE(lens.contains({4.1, 0}));
  // min over the small disk of x is at (2, 0), of -y at (3, 1).
  EXPECT_NEAR((lens.minimise_linear({1, 0}) - Vec2(2, 0)).norm(), 0.0, kTight);
  EXPECT_NEAR((lens.minimise_linear({0, -1}) - Vec2(3, 1)).norm(), 0.0, kTight);
  EXPECT_NEAR((Lens{small, big}.minimise_linear({1, 0}) - Vec2(2, 0)).norm(), 0.0, kTight);
  // Centre line g_big -> g_small: the lens's chord is [2, 4] on the x axis.
  const Lens::CentreLineEnds ends = lens.centre_line_ends({1, 0});
  EXPECT_NEAR((ends.on_a - Vec2(4, 0)).norm(), 0.0, kTight);
  EXPECT_NEAR((ends.on_b - Vec2(2, 0)).norm(), 0.0, kTight);
}

TEST(ConcentricDisks, NestedNotCoincident) {
  const Disk a{{5, 5}, 2};
  const Disk b{{5, 5}, 3};
  EXPECT_EQ(intersect_circles(a, b).relation, CircleRelation::Nested);
  const Lens lens{a, b};
  // Same centre: the centre line has no direction, the fallback gives it.
  const Lens::CentreLineEnds ends = lens.centre_line_ends({0, 1});
  EXPECT_NEAR((ends.on_a - Vec2(5, 7)).norm(), 0.0, kTight);
  EXPECT_NEAR((ends.on_b - Vec2(5, 3)).norm(), 0.0, kTight);
  EXPECT_NEAR((lens.minimise_linear({0, 1}) - Vec2(5, 3)).norm(), 0.0, kTight);
}

TEST(CoincidentDisks, SameCircle) {
  const Disk a{{1, 2}, 3};
  EXPECT_EQ(intersect_circles(a, a).relation, CircleRelation::Coincident);
  EXPECT_EQ(intersect_circles(a, a).count, 0);
  const Lens lens{a, a};
  EXPECT_FALSE(lens.empty());
  EXPECT_NEAR((lens.minimise_linear({0, 1}) - Vec2(1, -1)).norm(), 0.0, kTight);
  const Lens::CentreLineEnds ends = lens.centre_line_ends({1, 0});
  EXPECT_NEAR((ends.on_a - Vec2(4, 2)).norm(), 0.0, kTight);
  EXPECT_NEAR((ends.on_b - Vec2(-2, 2)).norm(), 0.0, kTight);
  // Zero direction (start == goal): still a point of the lens.
  const Lens::CentreLineEnds none = lens.centre_line_ends({0, 0});
  EXPECT_TRUE(lens.contains(none.on_a));
}

TEST(Boundary, PointsOnTheCircleAreInside) {
  const Disk d{{0, 0}, 500};
  EXPECT_TRUE(d.contains({500, 0}));
  // A constructed boundary point is a hair off the circle; it still counts.
  for (double t = 0.05; t < 6.3; t += 0.1) {
    EXPECT_TRUE(d.contains({500 * std::cos(t), 500 * std::sin(t)})) << t;
  }
  // The slack is 500e-9 + 1e-9 m: inside just below it, outside just above.
  EXPECT_TRUE(d.contains({500 + 4e-7, 0}));
  EXPECT_FALSE(d.contains({500 + 6e-7, 0}));
  EXPECT_FALSE(d.contains_strict({500 + 1e-12, 0}));
}

TEST(SegmentDisk, TangentSegmentAndZeroLength) {
  const Disk d{{0, 0}, 1};
  // The line y = 1 touches the circle at (0, 1): one parameter, s = 1/2.
  const auto touch = segment_disk_interval({-1, 1}, {1, 1}, d);
  ASSERT_TRUE(touch.has_value());
  EXPECT_NEAR(touch->lo, 0.5, 1e-4);
  EXPECT_NEAR(touch->hi, 0.5, 1e-4);
  EXPECT_FALSE(segment_disk_interval({-1, 1 + 1e-6}, {1, 1 + 1e-6}, d).has_value());
  // Zero-length segments: inside (also on the circle) or not.
  EXPECT_TRUE(segment_disk_interval({1, 0}, {1, 0}, d).has_value());
  EXPECT_FALSE(segment_disk_interval({1.1, 0}, {1.1, 0}, d).has_value());
  // Segment ending exactly on the circle, from inside and from outside.
  const auto in = segment_disk_interval({0, 0}, {1, 0}, d);
  ASSERT_TRUE(in.has_value());
  EXPECT_DOUBLE_EQ(in->lo, 0.0);
  EXPECT_DOUBLE_EQ(in->hi, 1.0);
  const auto out = segment_disk_interval({2, 0}, {1, 0}, d);
  ASSERT_TRUE(out.has_value());
  EXPECT_NEAR(out->lo, 1.0, 1e-8);
  EXPECT_DOUBLE_EQ(out->hi, 1.0);
}

// Handover points are built from the ends of Lens::clip and fed back into the next clip: they
// must lie inside the true disks up to rounding (a few ulps), not up to the slack, or the
// iteration drifts outward by one slack per sweep.
TEST(LensClip, EndsLieInTheTrueDisks) {
  std::uint64_t state = 12345;
  auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  int clipped = 0;
  for (int k = 0; k < 20000; ++k) {
    const double scale = k % 2 == 0 ? 1.0 : 500.0;
    const Vec2 offset = k % 3 == 0 ? Vec2(1e6, -1e6) : Vec2(0, 0);
    const Disk a{offset + scale * Vec2(uniform(-1, 1), uniform(-1, 1)), scale * uniform(0.2, 1.5)};
    const Disk b{offset + scale * Vec2(uniform(-1, 1), uniform(-1, 1)), scale * uniform(0.2, 1.5)};
    const Vec2 p = offset + scale * Vec2(uniform(-3, 3), uniform(-3, 3));
    const Vec2 q = offset + scale * Vec2(uniform(-3, 3), uniform(-3, 3));
    const auto chord = Lens{a, b}.clip(p, q);
    if (!chord) continue;
    ++clipped;
    for (const double s : {chord->lo, chord->hi}) {
      const Vec2 u = p + s * (q - p);
      const double ulps = 16.0 * 0x1.0p-52 * (offset.norm() + 4.0 * scale);
      EXPECT_LE(a.signed_distance(u), ulps) << k;
      EXPECT_LE(b.signed_distance(u), ulps) << k;
    }
  }
  EXPECT_GT(clipped, 1000);
}

// Far from the origin with small radii: ulp(1e6) = 1.2e-10 m, a hundredth of the slack of a
// 10 m disk (1.1e-8 m), so the answers are those of the same configuration at the origin.
TEST(FarFromOrigin, SameAnswersAsAtTheOrigin) {
  const Vec2 o(1e6, -1e6);
  const Disk a{o + Vec2(0, 0), 20};
  const Disk b{o + Vec2(32, 0), 20};
  const CircleIntersection x = intersect_circles(a, b);
  ASSERT_EQ(x.relation, CircleRelation::Crossing);
  // x = 16, h = sqrt(400 - 256) = 12.
  EXPECT_NEAR((x.points[0] - (o + Vec2(16, 12))).norm(), 0.0, 1e-9);
  EXPECT_NEAR((x.points[1] - (o + Vec2(16, -12))).norm(), 0.0, 1e-9);
  EXPECT_TRUE(a.contains(x.points[0]) && b.contains(x.points[0]));
  EXPECT_TRUE(a.contains(x.points[1]) && b.contains(x.points[1]));
  const Disk t{o + Vec2(40, 0), 20};
  EXPECT_EQ(intersect_circles(a, t).relation, CircleRelation::ExternalTangent);
  EXPECT_NEAR((intersect_circles(a, t).points[0] - (o + Vec2(20, 0))).norm(), 0.0, 1e-9);
  const auto clip = Lens{a, b}.clip(o + Vec2(-10, 0), o + Vec2(50, 0));
  ASSERT_TRUE(clip.has_value());
  // The lens spans x in [12, 20] of the 60 m segment from x = -10: s in [22/60, 30/60].
  EXPECT_NEAR(clip->lo, 22.0 / 60.0, 1e-9);
  EXPECT_NEAR(clip->hi, 30.0 / 60.0, 1e-9);
}

}  // namespace
}  // namespace cellfly::geometry
