#include "cellfly/geometry/coverage_decomposition.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "cellfly/geometry/circle_intersection.hpp"
#include "core/support/seeded_property.hpp"
#include "support/uniform_in.hpp"

namespace cellfly::geometry {
namespace {

using cellfly::testing::uniform_in;

const Portal* find_portal(const CoverageDecomposition& dec, int a, int b) {
  for (const Portal& p : dec.portals) {
    if ((p.cell_a == a && p.cell_b == b) || (p.cell_a == b && p.cell_b == a)) return &p;
  }
  return nullptr;
}

bool near(const Vec2& a, const Vec2& b, double tol = 1e-12) { return (a - b).norm() <= tol; }

TEST(CoverageDecomposition, EmptyAndSingle) {
  EXPECT_TRUE(decompose_coverage({}).portals.empty());
  const CoverageDecomposition one = decompose_coverage({{{3.0, 4.0}, 2.0}});
  EXPECT_TRUE(one.portals.empty());
  ASSERT_EQ(one.has_cell.size(), 1u);
  EXPECT_EQ(one.has_cell[0], 1);
  EXPECT_TRUE(one.portals_of(0).empty());
}

TEST(CoverageDecomposition, RejectsBadDisks) {
  EXPECT_THROW(decompose_coverage({{{0.0, 0.0}, -1.0}}), std::invalid_argument);
  EXPECT_THROW(decompose_coverage({{{std::nan(""), 0.0}, 1.0}}), std::invalid_argument);
}

// Unit disks at (0,0) and (1,0): the portal is the whole common chord x = 1/2,
// y in [-sqrt(3)/2, sqrt(3)/2]; both ends are circle crossings. end0 is right of a -> b.
TEST(CoverageDecomposition, TwoCrossingDisksShareTheChord) {
  const CoverageDecomposition dec = decompose_coverage({{{0.0, 0.0}, 1.0}, {{1.0, 0.0}, 1.0}});
  ASSERT_EQ(dec.portals.size(), 1u);
  const Portal& p = dec.portals[0];
  const double h = std::sqrt(3.0) / 2.0;
  const Vec2 right = p.cell_a == 0 ? Vec2(0.5, -h) : Vec2(0.5, h);
  EXPECT_TRUE(near(p.end0, right));
  EXPECT_TRUE(near(p.end1, Vec2(0.5, -right.y())));
  EXPECT_TRUE(p.corner0 && p.corner1);
  EXPECT_EQ(dec.portals_of(0).size(), 1u);
  EXPECT_EQ(dec.portals_of(1).size(), 1u);
}

// Radii 2 and 1.5 at distance 3: radical axis x = 10.75 / 6 (from x^2 - 4 = (x-3)^2 - 2.25).
TEST(CoverageDecomposition, UnequalRadiiUseTheRadicalAxis) {
  const CoverageDecomposition dec = decompose_coverage({{{0.0, 0.0}, 2.0}, {{3.0, 0.0}, 1.5}});
  ASSERT_EQ(dec.portals.size(), 1u);
  const double x = 10.75 / 6.0;
  const double h = std::sqrt(4.0 - x * x);
  const Portal& p = dec.portals[0];
  EXPECT_NEAR(p.end0.x(), x, 1e-12);
  EXPECT_NEAR(p.end1.x(), x, 1e-12);
  EXPECT_NEAR(std::abs(p.end0.y()), h, 1e-12);
  EXPECT_NEAR(p.length(), 2.0 * h, 1e-12);
}

TEST(CoverageDecomposition, TangentDisksTouchAtOnePoint) {
  const CoverageDecomposition dec = decompose_coverage({{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}});
  ASSERT_EQ(dec.portals.size(), 1u);
  EXPECT_TRUE(near(dec.portals[0].end0, Vec2(1.0, 0.0)));
  EXPECT_TRUE(near(dec.portals[0].end1, Vec2(1.0, 0.0)));
  EXPECT_TRUE(dec.portals[0].corner0 && dec.portals[0].corner1);
}

TEST(CoverageDecomposition, SeparateDisksHaveNoPortal) {
  const CoverageDecomposition dec = decompose_coverage({{{0.0, 0.0}, 1.0}, {{2.5, 0.0}, 1.0}});
  EXPECT_TRUE(dec.portals.empty());
  EXPECT_EQ(dec.has_cell[0] + dec.has_cell[1], 2);
}

TEST(CoverageDecomposition, NestedDiskGetsNoPortal) {
  // Disk 1 lies strictly inside disk 0: its power cell misses its own disk.
  const CoverageDecomposition dec = decompose_coverage({{{0.0, 0.0}, 2.0}, {{0.5, 0.0}, 0.5}});
  EXPECT_TRUE(dec.portals.empty());
  EXPECT_EQ(dec.has_cell[0], 1);
}

TEST(CoverageDecomposition, DuplicateKeepsOneCell) {
  const CoverageDecomposition dec = decompose_coverage({{{0.0, 0.0}, 1.0}, {{1.0, 0.0}, 1.0}, {{0.0, 0.0}, 1.0}});
  EXPECT_EQ(dec.representative[2], 0);
  EXPECT_EQ(dec.has_cell[2], 0);
  ASSERT_EQ(dec.portals.size(), 1u);
  EXPECT_NE(find_portal(dec, 0, 1), nullptr);
}

// Collinear centres 0, 1, 2 with radius 1: portals x = 0.5 and x = 1.5 only (disks 0 and 2
// touch at (1,0), which is inside disk 1).
TEST(CoverageDecomposition, CollinearCentres) {
  const CoverageDecomposition dec = decompose_coverage({{{0.0, 0.0}, 1.0}, {{1.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}});
  ASSERT_EQ(dec.portals.size(), 2u);
  const Portal* p01 = find_portal(dec, 0, 1);
  const Portal* p12 = find_portal(dec, 1, 2);
  ASSERT_TRUE(p01 && p12);
  EXPECT_NEAR(p01->end0.x(), 0.5, 1e-12);
  EXPECT_NEAR(p12->end0.x(), 1.5, 1e-12);
  EXPECT_NEAR(p01->length(), std::sqrt(3.0), 1e-12);
  EXPECT_EQ(find_portal(dec, 0, 2), nullptr);
}

// Equilateral triangle of side 1, radius 1: the three portals meet at the circumcentre
// (1/2, sqrt(3)/6), inside all disks (not a corner); their outer ends are circle crossings.
TEST(CoverageDecomposition, TriangleMeetsAtPowerVertex) {
  const double s3 = std::sqrt(3.0);
  const CoverageDecomposition dec = decompose_coverage({{{0.0, 0.0}, 1.0}, {{1.0, 0.0}, 1.0}, {{0.5, s3 / 2.0}, 1.0}});
  ASSERT_EQ(dec.portals.size(), 3u);
  const Vec2 centre(0.5, s3 / 6.0);
  for (const Portal& p : dec.portals) {
    const bool first_inner = near(p.end0, centre, 1e-12);
    const bool second_inner = near(p.end1, centre, 1e-12);
    EXPECT_NE(first_inner, second_inner);
    EXPECT_EQ(p.corner0, !first_inner);
    EXPECT_EQ(p.corner1, !second_inner);
  }
  const Portal* p01 = find_portal(dec, 0, 1);
  ASSERT_NE(p01, nullptr);
  EXPECT_NEAR(p01->length(), s3 / 2.0 + s3 / 6.0, 1e-12);
}

// (0,0) r 4, (3,0) r 2 and (7,0) r 4 are circles of one pencil: all pass through
// (3.5, +-sqrt(3.75)), and every radical axis is x = 3.5. The middle disk's power cell is a
// segment of that axis (its disk lies in the union of the other two), so it has no cell, and the
// outer two share one portal, the common chord from (3.5, -sqrt 3.75) to (3.5, sqrt 3.75). With a
// fourth disk (3.5, -6) r 3 below the line the triangulation is two-dimensional; the power vertex
// of the first, third and fourth is (3.5, -2.5625) (from x^2 + y^2 - 16 = (x - 3.5)^2 + (y + 6)^2
// - 9), outside the lens, so the chord is unchanged.
TEST(CoverageDecomposition, PencilOfCirclesKeepsTheOuterTwo) {
  const double h = std::sqrt(3.75);
  for (const bool planar : {false, true}) {
    SCOPED_TRACE(planar ? "with a fourth disk" : "collinear");
    std::vector<Disk> disks{{{0.0, 0.0}, 4.0}, {{3.0, 0.0}, 2.0}, {{7.0, 0.0}, 4.0}};
    if (planar) disks.push_back({{3.5, -6.0}, 3.0});
    const CoverageDecomposition dec = decompose_coverage(disks);
    EXPECT_EQ(dec.has_cell[1], 0);
    EXPECT_EQ(find_portal(dec, 0, 1), nullptr);
    EXPECT_EQ(find_portal(dec, 1, 2), nullptr);
    const Portal* p = find_portal(dec, 0, 2);
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(p->corner0 && p->corner1);
    EXPECT_TRUE(near(p->end0, Vec2(3.5, -h), 1e-12) || near(p->end0, Vec2(3.5, h), 1e-12));
    EXPECT_NEAR(p->length(), 2.0 * h, 1e-12);
  }
}

// ---- properties against brute force ------------------------------------------------------

std::vector<Disk> random_disks(int n, bool equal_radii) {
  std::vector<Disk> d;
  for (int i = 0; i < n; ++i) {
    const double x = *uniform_in(0, 4000) / 1000.0;
    const double y = *uniform_in(0, 4000) / 1000.0;
    const double r = equal_radii ? 0.7 : *uniform_in(200, 1200) / 1000.0;
    d.push_back({{x, y}, r});
  }
  return d;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i)
    i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  return i;
}

void check_against_brute_force(const std::vector<Disk>& disks) {
  const CoverageDecomposition dec = decompose_coverage(disks);
  const int n = static_cast<int>(disks.size());
  const double tol = 1e-7;
  auto strictly_inside_other = [&](const Vec2& p, int a, int b) {
    for (int k = 0; k < n; ++k) {
      if (k == a || k == b) continue;
      if ((p - disks[static_cast<std::size_t>(k)].center).norm() < disks[static_cast<std::size_t>(k)].radius - tol)
        return true;
    }
    return false;
  };
  for (const Portal& p : dec.portals) {
    const Disk& a = disks[static_cast<std::size_t>(p.cell_a)];
    const Disk& b = disks[static_cast<std::size_t>(p.cell_b)];
    for (const Vec2& e : {p.end0, p.end1, Vec2(0.5 * (p.end0 + p.end1))}) {
      // On the radical axis, inside both disks, and no other disk has smaller power.
      const double pa = dec.power(p.cell_a, e);
      const double pb = dec.power(p.cell_b, e);
      RC_ASSERT(std::abs(pa - pb) <= 1e-7);
      RC_ASSERT(pa <= 1e-7);
      for (int k = 0; k < n; ++k) RC_ASSERT(dec.power(k, e) >= pa - 1e-7);
    }
    if (p.corner0) {
      RC_ASSERT(std::abs((p.end0 - a.center).norm() - a.radius) <= tol);
      RC_ASSERT(std::abs((p.end0 - b.center).norm() - b.radius) <= tol);
    }
  }
  // Around each cell, consecutive portals meet at one power vertex (the same point, neither a
  // corner) or are joined by an arc of the cell's circle from a corner to a corner.
  for (int c = 0; c < n; ++c) {
    const auto row = dec.portals_of(c);
    for (std::size_t k = 0; k < row.size(); ++k) {
      const Portal& p = dec.portals[static_cast<std::size_t>(row[k])];
      const Portal& q = dec.portals[static_cast<std::size_t>(row[(k + 1) % row.size()])];
      const bool p0 = dec.first_end_is_end0(row[k], c);
      const bool q0 = dec.first_end_is_end0(row[(k + 1) % row.size()], c);
      const Vec2 last = p0 ? p.end1 : p.end0;
      const bool last_corner = p0 ? p.corner1 : p.corner0;
      const Vec2 first = q0 ? q.end0 : q.end1;
      const bool first_corner = q0 ? q.corner0 : q.corner1;
      RC_ASSERT(last_corner == first_corner);
      if (!last_corner) RC_ASSERT(last == first);
      if (last_corner) {
        const Disk& d = disks[static_cast<std::size_t>(c)];
        RC_ASSERT(std::abs((last - d.center).norm() - d.radius) <= tol);
        RC_ASSERT(std::abs((first - d.center).norm() - d.radius) <= tol);
      }
    }
  }
  // Every corner of the union (a circle crossing not strictly inside a third disk) is a
  // corner end of the portal of its two circles.
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const CircleIntersection cs =
          intersect_circles(disks[static_cast<std::size_t>(a)], disks[static_cast<std::size_t>(b)]);
      if (cs.relation != CircleRelation::Crossing) continue;
      for (int k = 0; k < 2; ++k) {
        const Vec2& c = cs.points[static_cast<std::size_t>(k)];
        if (strictly_inside_other(c, a, b)) continue;
        bool on_boundary_elsewhere = false;  // a third circle through c: degenerate, skip
        for (int m = 0; m < n; ++m) {
          if (m != a && m != b &&
              std::abs((c - disks[static_cast<std::size_t>(m)].center).norm() -
                       disks[static_cast<std::size_t>(m)].radius) <= tol)
            on_boundary_elsewhere = true;
        }
        if (on_boundary_elsewhere) continue;
        const Portal* p = find_portal(dec, a, b);
        RC_ASSERT(p != nullptr);
        RC_ASSERT((p->corner0 && near(p->end0, c, 1e-9)) || (p->corner1 && near(p->end1, c, 1e-9)));
      }
    }
  }
  // Components of the portal graph equal those of the disk-overlap graph.
  std::vector<int> by_portal(static_cast<std::size_t>(n));
  std::vector<int> by_overlap(static_cast<std::size_t>(n));
  std::iota(by_portal.begin(), by_portal.end(), 0);
  std::iota(by_overlap.begin(), by_overlap.end(), 0);
  for (const Portal& p : dec.portals)
    by_portal[static_cast<std::size_t>(find_root(by_portal, p.cell_a))] = find_root(by_portal, p.cell_b);
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (disks_overlap(disks[static_cast<std::size_t>(a)], disks[static_cast<std::size_t>(b)])) {
        by_overlap[static_cast<std::size_t>(find_root(by_overlap, a))] = find_root(by_overlap, b);
      }
    }
  }
  // Compare on the centres: centre a is covered, and lies in the cell of least power.
  auto cell_of = [&](const Vec2& p) {
    int best = -1;
    for (int k = 0; k < n; ++k) {
      if (dec.has_cell[static_cast<std::size_t>(k)] && (best < 0 || dec.power(k, p) < dec.power(best, p))) best = k;
    }
    return best;
  };
  for (int a = 0; a < n; ++a) {
    const int ca = cell_of(disks[static_cast<std::size_t>(a)].center);
    for (int b = a + 1; b < n; ++b) {
      const int cb = cell_of(disks[static_cast<std::size_t>(b)].center);
      RC_ASSERT((find_root(by_portal, ca) == find_root(by_portal, cb)) ==
                (find_root(by_overlap, a) == find_root(by_overlap, b)));
    }
  }
}

TEST(CoverageDecompositionProperty, EqualRadiiMatchBruteForce) {
  cellfly::testing::check_seeded([] { check_against_brute_force(random_disks(*uniform_in(1, 40), true)); }, 20240601,
                                 150);
}

TEST(CoverageDecompositionProperty, UnequalRadiiMatchBruteForce) {
  cellfly::testing::check_seeded([] { check_against_brute_force(random_disks(*uniform_in(1, 40), false)); }, 20240602,
                                 150);
}

// Equal radii are decomposed by a Delaunay triangulation (the power diagram is then the Voronoi
// diagram), unequal ones by the regular triangulation: a far-away disk of another radius makes
// the same disks take the other way, and the portals and rows must not change.
TEST(CoverageDecompositionProperty, DelaunayAndRegularTriangulationsAgree) {
  cellfly::testing::check_seeded(
      [] {
        const std::vector<Disk> disks = random_disks(*uniform_in(1, 40), true);
        std::vector<Disk> with_far = disks;
        with_far.push_back({{1e6, 1e6}, 0.3});  // separate from every other: no portal of its own
        const CoverageDecomposition a = decompose_coverage(disks);
        const CoverageDecomposition b = decompose_coverage(with_far);
        RC_ASSERT(a.portals.size() == b.portals.size());
        for (std::size_t k = 0; k < a.portals.size(); ++k) {
          const Portal& p = a.portals[k];
          const Portal& q = b.portals[k];
          RC_ASSERT(p.cell_a == q.cell_a);
          RC_ASSERT(p.cell_b == q.cell_b);
          RC_ASSERT(p.corner0 == q.corner0);
          RC_ASSERT(p.corner1 == q.corner1);
          RC_ASSERT(near(p.end0, q.end0, 1e-9));
          RC_ASSERT(near(p.end1, q.end1, 1e-9));
        }
        for (int c = 0; c < static_cast<int>(disks.size()); ++c) {
          RC_ASSERT(a.has_cell[static_cast<std::size_t>(c)] == b.has_cell[static_cast<std::size_t>(c)]);
          RC_ASSERT(a.isolated[static_cast<std::size_t>(c)] == b.isolated[static_cast<std::size_t>(c)]);
          // The same counter-clockwise cycle of portals, from wherever each starts.
          std::vector<int> ra(a.portals_of(c).begin(), a.portals_of(c).end());
          std::vector<int> rb(b.portals_of(c).begin(), b.portals_of(c).end());
          RC_ASSERT(ra.size() == rb.size());
          if (ra.empty()) continue;
          std::rotate(ra.begin(), std::min_element(ra.begin(), ra.end()), ra.end());
          std::rotate(rb.begin(), std::min_element(rb.begin(), rb.end()), rb.end());
          RC_ASSERT(ra == rb);
        }
        RC_ASSERT(b.has_cell.back() == 1);
        RC_ASSERT(b.isolated.back() == 1);
      },
      20261214, 200);
}

// Bitwise the same portals, cell rows and representatives.
void expect_identical(const CoverageDecomposition& a, const CoverageDecomposition& b) {
  RC_ASSERT(a.portals.size() == b.portals.size());
  for (std::size_t k = 0; k < a.portals.size(); ++k) {
    const Portal& p = a.portals[k];
    const Portal& q = b.portals[k];
    RC_ASSERT(p.cell_a == q.cell_a);
    RC_ASSERT(p.cell_b == q.cell_b);
    RC_ASSERT(p.end0 == q.end0);
    RC_ASSERT(p.end1 == q.end1);
    RC_ASSERT(p.corner0 == q.corner0);
    RC_ASSERT(p.corner1 == q.corner1);
    RC_ASSERT(p.vertex0 == q.vertex0);
    RC_ASSERT(p.vertex1 == q.vertex1);
  }
  RC_ASSERT(a.representative == b.representative);
  RC_ASSERT(a.has_cell == b.has_cell);
  for (int c = 0; c < static_cast<int>(a.has_cell.size()); ++c) {
    const auto ra = a.portals_of(c);
    const auto rb = b.portals_of(c);
    RC_ASSERT(std::vector<int>(ra.begin(), ra.end()) == std::vector<int>(rb.begin(), rb.end()));
  }
}

// CGAL's triangulations visit their edges in an order that follows memory addresses; the
// decomposition must not: the same disks, built with the heap laid out differently, give the
// same decomposition bit for bit. Small integer grids make co-circular sites and nested disks
// (removed from the triangulation, whose holes then have several fillings) common.
TEST(CoverageDecompositionProperty, DoesNotDependOnTheHeapLayout) {
  cellfly::testing::check_seeded(
      [] {
        const int n = *uniform_in(3, 30);
        std::vector<Disk> disks;
        for (int i = 0; i < n; ++i) {
          disks.push_back(
              {{static_cast<double>(*uniform_in(0, 12) * 100), static_cast<double>(*uniform_in(0, 12) * 100)},
               static_cast<double>(*uniform_in(1, 8) * 100)});
        }
        const CoverageDecomposition first = decompose_coverage(disks);
        std::vector<std::unique_ptr<char[]>> clutter;
        for (int k = 0; k < 64; ++k)
          clutter.push_back(std::make_unique<char[]>(static_cast<std::size_t>(*uniform_in(1, 20000))));
        for (int k = 0; k < 64; k += 2) clutter[static_cast<std::size_t>(k)].reset();
        expect_identical(first, decompose_coverage(disks));
      },
      20261219, 300);
}

}  // namespace
}  // namespace cellfly::geometry
