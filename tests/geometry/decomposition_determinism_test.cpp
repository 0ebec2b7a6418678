// The decompositions of one set of disks are the same, bit for bit, however memory is laid out
// when they are built: CGAL reports triangulation edges from the face of lower address, and the
// portals used to inherit that order and direction (and with them the last bits of their ends,
// and the search's tie-breaking).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "cellfly/geometry/coverage_decomposition.hpp"
#include "cellfly/geometry/navigation_mesh.hpp"

namespace cellfly::geometry {
namespace {

// Hexagonal sites 900 m apart, jittered by a fixed pseudo-random sequence, radius 500 m.
std::vector<Disk> jittered_hex() {
  std::vector<Disk> disks;
  unsigned long long state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5;
  };
  for (int row = 0; row < 7; ++row) {
    for (int col = 0; col < 7; ++col) {
      const double x = 900.0 * (col + 0.5 * (row % 2)) + 180.0 * next();
      const double y = 900.0 * std::sqrt(0.75) * row + 180.0 * next();
      disks.push_back({{x, y}, 500.0});
    }
  }
  return disks;
}

void expect_same_portals(const ConvexMesh& a, const ConvexMesh& b) {
  ASSERT_EQ(a.portals.size(), b.portals.size());
  std::size_t differing = 0;  // portals not identical in cells and (exactly) in ends
  for (std::size_t k = 0; k < a.portals.size(); ++k) {
    const Portal& p = a.portals[k];
    const Portal& q = b.portals[k];
    if (p.cell_a != q.cell_a || p.cell_b != q.cell_b || p.end0 != q.end0 || p.end1 != q.end1) ++differing;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(a.portal_ids, b.portal_ids);
  EXPECT_EQ(a.portal_offsets, b.portal_offsets);
}

TEST(DecompositionDeterminism, SameResultWhileOthersAreAlive) {
  const std::vector<Disk> disks = jittered_hex();
  // All kept alive, with allocations in between, so that each is built at other addresses.
  std::vector<std::unique_ptr<CoverageDecomposition>> decs;
  std::vector<std::unique_ptr<NavigationMesh>> meshes;
  std::vector<std::vector<char>> spacers;
  for (int k = 0; k < 6; ++k) {
    spacers.emplace_back(static_cast<std::size_t>(1000 + 4099 * k));
    decs.push_back(std::make_unique<CoverageDecomposition>(decompose_coverage(disks)));
    meshes.push_back(std::make_unique<NavigationMesh>(build_navigation_mesh(*decs.back())));
  }
  for (int k = 1; k < 6; ++k) {
    SCOPED_TRACE(k);
    expect_same_portals(*decs[0], *decs[static_cast<std::size_t>(k)]);
    expect_same_portals(*meshes[0], *meshes[static_cast<std::size_t>(k)]);
    ASSERT_EQ(meshes[0]->vertices.size(), meshes[static_cast<std::size_t>(k)]->vertices.size());
    EXPECT_EQ(meshes[0]->vertices, meshes[static_cast<std::size_t>(k)]->vertices);
  }
  // Each portal is directed from its lower station (the canonical direction).
  for (const Portal& p : decs[0]->portals) EXPECT_LT(p.cell_a, p.cell_b);
}

}  // namespace
}  // namespace cellfly::geometry
