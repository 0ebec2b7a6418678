#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cellfly/geometry/circle_intersection.hpp"
#include "cellfly/geometry/disk_index.hpp"
#include "cellfly/geometry/segment_disk.hpp"
#include "cellfly/geometry/union_corners.hpp"

namespace cellfly::geometry {
namespace {

// Coverage of [0, 1] by every disk's interval, without the grid: the reference. A point is
// covered within tolerance when |x - c| <= R + slack(R): the roots of |p - c + s (q - p)|^2 =
// (R + slack(R))^2 by the quadratic formula.
bool brute_covers_segment(const std::vector<Disk>& disks, const Vec2& p, const Vec2& q) {
  std::vector<Interval> in;
  const Vec2 f = q - p;
  for (const Disk& d : disks) {
    const Vec2 m = p - d.center;
    const double r = d.radius + slack(d.radius);
    const double a = f.squaredNorm();
    const double b = m.dot(f);
    const double disc = b * b - a * (m.squaredNorm() - r * r);
    if (disc < 0.0) continue;
    const double lo = std::max(0.0, (-b - std::sqrt(disc)) / a);
    const double hi = std::min(1.0, (-b + std::sqrt(disc)) / a);
    if (lo <= hi) in.push_back({lo, hi});
  }
  std::sort(in.begin(), in.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  double reach = 0.0;
  bool started = false;
  for (const Interval& i : in) {
    if (i.lo > reach + 1e-12) break;
    started = started || i.lo <= 1e-12;
    reach = std::max(reach, i.hi);
  }
  return started && reach >= 1.0 - 1e-12;
}

std::vector<Disk> random_disks(std::mt19937_64& rng, int n, double box, double rmin, double rmax) {
  std::uniform_real_distribution<double> u(0.0, box);
  std::uniform_real_distribution<double> r(rmin, rmax);
  std::vector<Disk> disks;
  for (int i = 0; i < n; ++i) disks.push_back({{u(rng), u(rng)}, r(rng)});
  return disks;
}

TEST(DiskIndex, SegmentCoverageByHand) {
  // Unit disks at (0,0) and (1.5,0) overlap on x in [0.5, 1]; (3,0) is apart (gap (2.5, 2)).
  const DiskIndex index({{{0.0, 0.0}, 1.0}, {{1.5, 0.0}, 1.0}, {{4.0, 0.0}, 1.0}});
  EXPECT_TRUE(index.covers_segment({-1.0, 0.0}, {2.5, 0.0}));
  EXPECT_FALSE(index.covers_segment({-1.0, 0.0}, {3.5, 0.0}));
  // Through the waist of the first two: the circles cross at x = 0.75, |y| = sqrt(1 - 0.5625).
  const double h = std::sqrt(1.0 - 0.5625);
  EXPECT_TRUE(index.covers_segment({0.0, -0.99 * h}, {1.5, -0.99 * h}));
  EXPECT_FALSE(index.covers_segment({0.0, -1.01 * h}, {1.5, -1.01 * h}));
  // A point segment and segments that start outside every disk.
  EXPECT_TRUE(index.covers_segment({0.2, 0.2}, {0.2, 0.2}));
  EXPECT_FALSE(index.covers_segment({-5.0, 0.0}, {0.0, 0.0}));
  EXPECT_FALSE(DiskIndex({}).covers_segment({0.0, 0.0}, {0.0, 0.0}));
}

// Disks 1e-10 apart overlap within tolerance (disks_overlap) and so join along a segment,
// as in the association graph; a gap of 1e-3 does not.
TEST(DiskIndex, NearlyTangentDisksJoin) {
  EXPECT_TRUE(DiskIndex({{{0.0, 0.0}, 1.0}, {{2.0 + 1e-10, 0.0}, 1.0}}).covers_segment({-0.5, 0.0}, {2.5, 0.0}));
  EXPECT_FALSE(DiskIndex({{{0.0, 0.0}, 1.0}, {{2.001, 0.0}, 1.0}}).covers_segment({-0.5, 0.0}, {2.5, 0.0}));
}

// Coverage is decided across the segment (each point within its disk's slack), not along it.
TEST(DiskIndex, SegmentCoverageMeasuresTheDistanceFromTheDisks) {
  // A segment over the unit disk along y = 1 + e, |x| <= 1e-5: every point is between e and
  // e + 5e-11 outside. Within the slack (2e-9 m for a unit disk) it is covered, like a point
  // (`covers`); beyond, not.
  const DiskIndex unit({{{0.0, 0.0}, 1.0}});
  EXPECT_TRUE(unit.covers_segment({-1e-5, 1.0 + 1e-9}, {1e-5, 1.0 + 1e-9}));
  EXPECT_TRUE(unit.covers({0.0, 1.0 + 1e-9}));
  EXPECT_FALSE(unit.covers_segment({-1e-5, 1.0 + 4e-9}, {1e-5, 1.0 + 4e-9}));
  EXPECT_FALSE(unit.covers({0.0, 1.0 + 4e-9}));
  // A short chord of a large circle far from the origin, between points 2e-10 m outside it
  // (rounding at 1e6 m is 1.2e-10 m): r 832 at (1e6, -1e6), a chord of 4 cm. Along y the
  // true circle holds |x| <= sqrt(0.02^2 - 2 * 832 * 2e-10) = 0.02 - 8.3e-6 of it, so measured
  // along the segment 8.3e-6 m of each end are outside, ten times the slack (8.3e-7 m),
  // while no point is more than 3e-10 m outside the disk (2e-10 plus the rounding of y).
  const Vec2 c(1.0e6, -1.0e6);
  const double r = 832.0;
  const double half = 0.02;
  const double y = std::sqrt(r * r - half * half) + 2e-10;
  const DiskIndex big({{c, r}});
  const Vec2 p = c + Vec2(-half, y);
  const Vec2 q = c + Vec2(half, y);
  EXPECT_TRUE(big.covers_segment(p, q));
  EXPECT_TRUE(big.covers_segment(q, p));
  // Moved out by twice the slack, it is not.
  const Vec2 out(0.0, 2.0 * slack(r));
  EXPECT_FALSE(big.covers_segment(p + out, q + out));
}

TEST(DiskIndex, SegmentCoverageMatchesBruteForce) {
  std::mt19937_64 rng(20240611);
  int covered = 0;
  int total = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<Disk> disks = random_disks(rng, 60, 3000.0, 150.0, 600.0);
    const DiskIndex index(disks);
    std::uniform_real_distribution<double> u(-200.0, 3200.0);
    for (int k = 0; k < 200; ++k) {
      const Vec2 p(u(rng), u(rng));
      const Vec2 q(u(rng), u(rng));
      const bool expected = brute_covers_segment(disks, p, q);
      EXPECT_EQ(index.covers_segment(p, q), expected) << "trial " << trial << " segment " << k;
      covered += expected ? 1 : 0;
      ++total;
    }
  }
  // Both outcomes are exercised.
  EXPECT_GT(covered, total / 20);
  EXPECT_LT(covered, total - total / 20);
}

TEST(DiskIndex, OverlappingPairsAndMeetingDisksMatchBruteForce) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<Disk> disks = random_disks(rng, 80, 5000.0, 50.0, 700.0);
    const DiskIndex index(disks);
    std::vector<std::pair<int, int>> expected;
    for (int i = 0; i < 80; ++i)
      for (int j = i + 1; j < 80; ++j)
        if (disks_overlap(disks[static_cast<std::size_t>(i)], disks[static_cast<std::size_t>(j)]))
          expected.emplace_back(i, j);
    EXPECT_EQ(index.overlapping_pairs(), expected);

    std::uniform_real_distribution<double> u(0.0, 5000.0);
    const Vec2 p(u(rng), u(rng));
    const Vec2 q(u(rng), u(rng));
    std::vector<int> meeting = index.disks_meeting_segment(p, q);
    std::sort(meeting.begin(), meeting.end());
    std::vector<int> brute;
    for (int i = 0; i < 80; ++i)
      if (segment_disk_interval(p, q, disks[static_cast<std::size_t>(i)])) brute.push_back(i);
    EXPECT_EQ(meeting, brute);
  }
}

TEST(UnionCorners, ThreeDisksByHand) {
  // Unit disks at (0,0), (1.6,0), (0.8,1.2): each pair crosses at two points; of the six,
  // the three inner ones are inside the third disk, the three outer ones are corners.
  const DiskIndex index({{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}, {{0.8, 1.2}, 1.0}});
  const std::vector<UnionCorner> corners = union_corners(index);
  ASSERT_EQ(corners.size(), 3u);
  // Circles 0 and 1 meet at (0.8, +-0.6): (0.8, 0.6) is inside disk 2 (distance 0.6).
  EXPECT_EQ(corners[0].disk_a, 0);
  EXPECT_EQ(corners[0].disk_b, 1);
  EXPECT_NEAR(corners[0].point.x(), 0.8, 1e-12);
  EXPECT_NEAR(corners[0].point.y(), -0.6, 1e-12);
}

TEST(UnionCorners, TangentNestedAndCoincident) {
  // Tangent pair: one corner at the touching point. A disk inside another adds none,
  // and a coincident copy adds none of its own.
  const DiskIndex tangent({{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}, {{0.2, 0.0}, 0.3}});
  const std::vector<UnionCorner> c = union_corners(tangent);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].point.x(), 1.0, 1e-12);
  EXPECT_NEAR(c[0].point.y(), 0.0, 1e-12);
  const DiskIndex same({{{0.0, 0.0}, 1.0}, {{0.0, 0.0}, 1.0}});
  EXPECT_TRUE(union_corners(same).empty());
}

TEST(UnionCorners, MatchBruteForce) {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<Disk> disks = random_disks(rng, 40, 3000.0, 200.0, 600.0);
    std::size_t expected = 0;
    for (std::size_t i = 0; i < disks.size(); ++i) {
      for (std::size_t j = i + 1; j < disks.size(); ++j) {
        const CircleIntersection x = intersect_circles(disks[i], disks[j]);
        if (x.relation == CircleRelation::Coincident || x.relation == CircleRelation::Nested) continue;
        for (int k = 0; k < x.count; ++k) {
          const Vec2& p = x.points[static_cast<std::size_t>(k)];
          bool inside = false;
          for (std::size_t m = 0; m < disks.size(); ++m) {
            if (m == i || m == j) continue;
            const double r = disks[m].radius - slack(disks[m].radius);
            inside = inside || (p - disks[m].center).norm() < r;
          }
          expected += inside ? 0 : 1;
        }
      }
    }
    EXPECT_EQ(union_corners(DiskIndex(disks)).size(), expected);
  }
}

TEST(UnionCorners, BendTestRejectsDirectionsIntoTheWedge) {
  // Corner (0.8, -0.6) of unit disks at (0,0) and (1.6,0): the outside wedge opens downwards.
  const DiskIndex index({{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}});
  const UnionCorner c{{0.8, -0.6}, 0, 1};
  EXPECT_FALSE(may_bend_arriving(c, {0.0, -1.0}, index));  // continuing straight down leaves the union
  EXPECT_TRUE(may_bend_arriving(c, {1.0, 0.3}, index));    // from lower left, grazing the corner
  EXPECT_TRUE(may_bend_arriving(c, {0.0, 1.0}, index));
}

}  // namespace
}  // namespace cellfly::geometry
