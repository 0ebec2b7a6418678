#include "cellfly/geometry/merged_mesh.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "core/support/seeded_property.hpp"
#include "support/uniform_in.hpp"

namespace cellfly::geometry {
namespace {

using cellfly::testing::uniform_in;
using Kind = NavigationMesh::Kind;

double triangle_area(const NavigationMesh::Cell& c) { return 0.5 * cross(c.pts[1] - c.pts[0], c.pts[2] - c.pts[0]); }

// Convex hull (Andrew's monotone chain), counter-clockwise, without collinear points.
std::vector<Vec2> hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> h(2 * pts.size());
  std::size_t k = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t floor = k;
    for (const Vec2& p : pts) {
      while (k >= floor + 2 && cross(h[k - 1] - h[k - 2], p - h[k - 2]) <= 0.0) --k;
      h[k++] = p;
    }
    --k;
    std::reverse(pts.begin(), pts.end());
  }
  h.resize(k);
  return h;
}

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

// Every merged cell is convex (its triangles fill their own convex hull), has at most
// max_corners vertices, and the portals are the navigation mesh's minus the ones inside.
void check_merged(const NavigationMesh& nav, const MergedMesh& m, std::size_t max_corners) {
  ASSERT_EQ(m.cell_of.size(), nav.cells.size());
  std::map<int, std::vector<int>> members;
  for (std::size_t c = 0; c < nav.cells.size(); ++c) members[m.cell_of[c]].push_back(static_cast<int>(c));
  ASSERT_EQ(members.size(), m.mesh.cell_count());
  for (const auto& [cell, group] : members) {
    if (group.size() == 1) continue;
    std::vector<Vec2> pts;
    double area = 0.0;
    for (int c : group) {
      const auto& t = nav.cells[static_cast<std::size_t>(c)];
      ASSERT_EQ(t.kind, Kind::Triangle) << "only triangles merge";
      pts.insert(pts.end(), t.pts.begin(), t.pts.end());
      area += triangle_area(t);
    }
    const std::vector<Vec2> h = hull(pts);
    RC_ASSERT(std::abs(polygon_area(h) - area) <= 1e-9 * area);
    RC_ASSERT(h.size() <= max_corners);
  }
  using Key = std::tuple<double, double, double, double, int, int, int, int>;
  auto key = [](const Portal& p, int a, int b) {
    return Key{p.end0.x(), p.end0.y(), p.end1.x(), p.end1.y(), p.vertex0, p.vertex1, a, b};
  };
  std::size_t inside = 0;
  std::vector<Key> expected;
  for (const Portal& p : nav.portals) {
    const int a = m.cell_of[static_cast<std::size_t>(p.cell_a)];
    const int b = m.cell_of[static_cast<std::size_t>(p.cell_b)];
    if (a == b) {
      ++inside;
    } else {
      expected.push_back(key(p, a, b));
    }
  }
  std::vector<Key> actual;
  for (const Portal& q : m.mesh.portals) actual.push_back(key(q, q.cell_a, q.cell_b));
  std::sort(expected.begin(), expected.end());
  std::sort(actual.begin(), actual.end());
  RC_ASSERT(actual == expected);
  // Merging joins polygons along a tree of removed portals: one cell fewer per portal.
  RC_ASSERT(nav.cells.size() - m.mesh.cell_count() == inside);
}

// Four disks on a unit square, each crossing all others: the coverage's four outer corners
// form a square (a rotated one), which the triangulation cuts into two triangles; merged,
// they are one cell.
TEST(MergedMesh, TwoTrianglesOfASquareBecomeOne) {
  const NavigationMesh nav = build_navigation_mesh(
      decompose_coverage({{{0.0, 0.0}, 0.75}, {{1.0, 0.0}, 0.75}, {{1.0, 1.0}, 0.75}, {{0.0, 1.0}, 0.75}}));
  int triangles = 0;
  for (const auto& c : nav.cells) triangles += c.kind == Kind::Triangle ? 1 : 0;
  ASSERT_EQ(triangles, 2);
  ASSERT_EQ(nav.cells.size(), 6u);  // and four caps
  const MergedMesh m = merge_convex_cells(nav);
  EXPECT_EQ(m.mesh.cell_count(), 5u);
  EXPECT_EQ(m.mesh.portals.size(), nav.portals.size() - 1);
  check_merged(nav, m, 12);
}

// A limit of three corners keeps every triangle apart.
TEST(MergedMesh, ACornerLimitOfThreeMergesNothing) {
  const NavigationMesh nav = build_navigation_mesh(
      decompose_coverage({{{0.0, 0.0}, 0.75}, {{1.0, 0.0}, 0.75}, {{1.0, 1.0}, 0.75}, {{0.0, 1.0}, 0.75}}));
  const MergedMesh m = merge_convex_cells(nav, 3);
  EXPECT_EQ(m.mesh.cell_count(), nav.cells.size());
  EXPECT_EQ(m.mesh.portals.size(), nav.portals.size());
}

TEST(MergedMesh, RandomCoveragesMergeIntoConvexCells) {
  cellfly::testing::check_seeded(
      [] {
        const int n = *uniform_in(1, 80);
        const double side = 600.0 * std::sqrt(static_cast<double>(n));
        std::vector<Disk> disks;
        for (int i = 0; i < n; ++i) {
          disks.push_back({{*uniform_in(0, static_cast<int>(side)) * 1.0, *uniform_in(0, static_cast<int>(side)) * 1.0},
                           *uniform_in(300, 700) * 1.0});
        }
        const std::size_t max_corners = static_cast<std::size_t>(*uniform_in(3, 16));
        const NavigationMesh nav = build_navigation_mesh(decompose_coverage(disks));
        check_merged(nav, merge_convex_cells(nav, max_corners), max_corners);
        RC_ASSERT(!::testing::Test::HasFailure());
      },
      5101, 300);
}

}  // namespace
}  // namespace cellfly::geometry
