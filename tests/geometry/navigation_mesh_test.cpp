#include "cellfly/geometry/navigation_mesh.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cmath>
#include <numbers>

#include "core/support/seeded_property.hpp"
#include "support/uniform_in.hpp"

namespace cellfly::geometry {
namespace {

using cellfly::testing::uniform_in;
using Kind = NavigationMesh::Kind;

NavigationMesh mesh_of(const std::vector<Disk>& disks) { return build_navigation_mesh(decompose_coverage(disks)); }

int count(const NavigationMesh& m, Kind kind) {
  int n = 0;
  for (const auto& c : m.cells) n += c.kind == kind ? 1 : 0;
  return n;
}

TEST(NavigationMesh, SingleDiskIsOneCell) {
  const NavigationMesh m = mesh_of({{{1.0, 2.0}, 3.0}});
  ASSERT_EQ(m.cells.size(), 1u);
  EXPECT_EQ(m.cells[0].kind, Kind::Disk);
  EXPECT_TRUE(m.portals.empty());
  EXPECT_TRUE(m.contains(0, {1.0, 4.9}, 0.0));
  EXPECT_FALSE(m.contains(0, {1.0, 5.1}, 0.0));
}

// Two crossing disks: the chord of each outer arc is the common chord itself, so the domain
// is flat and the two caps (each the whole cell) meet across it.
TEST(NavigationMesh, TwoDisksAreTwoCapsAcrossTheChord) {
  const NavigationMesh m = mesh_of({{{0.0, 0.0}, 1.0}, {{1.0, 0.0}, 1.0}});
  EXPECT_EQ(count(m, Kind::Cap), 2);
  EXPECT_EQ(count(m, Kind::Triangle), 0);
  ASSERT_EQ(m.portals.size(), 1u);
  EXPECT_NEAR(m.portals[0].length(), std::sqrt(3.0), 1e-12);
}

// Three mutually crossing unit disks (equilateral, side 1): three outer corners, one triangle
// between their chords, three caps.
TEST(NavigationMesh, ThreeDisksAreATriangleAndThreeCaps) {
  const double s3 = std::sqrt(3.0);
  const NavigationMesh m = mesh_of({{{0.0, 0.0}, 1.0}, {{1.0, 0.0}, 1.0}, {{0.5, s3 / 2.0}, 1.0}});
  EXPECT_EQ(count(m, Kind::Triangle), 1);
  EXPECT_EQ(count(m, Kind::Cap), 3);
  EXPECT_EQ(m.portals.size(), 3u);
  EXPECT_EQ(m.vertices.size(), 3u);
}

TEST(NavigationMesh, TangentDisksMeetAtOnePoint) {
  const NavigationMesh m = mesh_of({{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}});
  EXPECT_EQ(count(m, Kind::Disk), 2);
  ASSERT_EQ(m.portals.size(), 1u);
  EXPECT_EQ(m.portals[0].end0, m.portals[0].end1);
  EXPECT_NEAR((m.portals[0].end0 - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
}

// Circles of one pencil, all through (3.5, +-sqrt(3.75)): the middle disk lies in the union of
// the outer two, which meet across their common chord as two disks do, two corners (the
// pencil's common points, computed once). With a fourth disk (3.5, -6) r 3 below the line the
// three remaining disks cross pairwise around a hole (their power vertex (3.5, -2.5625) is in
// none of them: 3.5^2 + 2.5625^2 > 16, 3.4375 > 3): three corners and caps outside, three
// around the hole.
TEST(NavigationMesh, PencilOfCirclesThroughIrrationalPoints) {
  const NavigationMesh line = mesh_of({{{0.0, 0.0}, 4.0}, {{3.0, 0.0}, 2.0}, {{7.0, 0.0}, 4.0}});
  EXPECT_EQ(count(line, Kind::Cap), 2);
  EXPECT_EQ(count(line, Kind::Triangle), 0);
  EXPECT_EQ(line.vertices.size(), 2u);
  ASSERT_EQ(line.portals.size(), 1u);
  EXPECT_NEAR(line.portals[0].length(), 2.0 * std::sqrt(3.75), 1e-12);
  const NavigationMesh planar = mesh_of({{{0.0, 0.0}, 4.0}, {{3.0, 0.0}, 2.0}, {{7.0, 0.0}, 4.0}, {{3.5, -6.0}, 3.0}});
  EXPECT_EQ(count(planar, Kind::Cap), 6);
  EXPECT_EQ(planar.vertices.size(), 6u);
  EXPECT_GE(count(planar, Kind::Triangle), 2);
}

// Six unit disks on a hexagon of circumradius 1.8: an annulus of triangles between the
// outer and inner chord hexagons, twelve caps.
TEST(NavigationMesh, RingAroundAHole) {
  std::vector<Disk> ring;
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    ring.push_back({{1.8 * std::cos(a), 1.8 * std::sin(a)}, 1.0});
  }
  const NavigationMesh m = mesh_of(ring);
  EXPECT_EQ(count(m, Kind::Cap), 12);
  EXPECT_EQ(count(m, Kind::Triangle), 12);
  EXPECT_EQ(m.vertices.size(), 12u);
  int containing_centre = 0;
  for (std::size_t c = 0; c < m.cells.size(); ++c)
    containing_centre += m.contains(static_cast<int>(c), {0.0, 0.0}, 0.0);
  EXPECT_EQ(containing_centre, 0);  // the hole
}

// ---- properties ----------------------------------------------------------------------------

void check_partition(const std::vector<Disk>& disks) {
  const NavigationMesh m = mesh_of(disks);
  for (const Portal& p : m.portals) {
    RC_ASSERT(p.vertex0 >= 0 && p.vertex1 >= 0);
    RC_ASSERT(m.vertices[static_cast<std::size_t>(p.vertex0)] == p.end0);
    RC_ASSERT(m.vertices[static_cast<std::size_t>(p.vertex1)] == p.end1);
    for (const Vec2& x : {p.end0, p.end1, Vec2(0.5 * (p.end0 + p.end1))}) {
      RC_ASSERT(m.contains(p.cell_a, x, 1e-9));
      RC_ASSERT(m.contains(p.cell_b, x, 1e-9));
    }
  }
  // Random points: inside the union <=> in exactly one cell (boundaries have measure zero).
  for (int k = 0; k < 400; ++k) {
    const Vec2 x(*uniform_in(-2000, 7000) / 1000.0, *uniform_in(-2000, 7000) / 1000.0);
    double depth = -1e9;  // how deep inside the union x is
    for (const Disk& d : disks) depth = std::max(depth, d.radius - (x - d.center).norm());
    if (std::abs(depth) < 1e-6) continue;
    int in = 0;
    for (std::size_t c = 0; c < m.cells.size(); ++c) in += m.contains(static_cast<int>(c), x, 0.0) ? 1 : 0;
    RC_ASSERT(in == (depth > 0.0 ? 1 : 0));
  }
}

TEST(NavigationMeshProperty, CellsPartitionTheCoverage) {
  cellfly::testing::check_seeded(
      [] {
        const int n = *uniform_in(1, 40);
        std::vector<Disk> disks;
        for (int i = 0; i < n; ++i) {
          disks.push_back(
              {{*uniform_in(0, 5000) / 1000.0, *uniform_in(0, 5000) / 1000.0}, *uniform_in(200, 1200) / 1000.0});
        }
        check_partition(disks);
      },
      5101, 200);
}

}  // namespace
}  // namespace cellfly::geometry
