#pragma once

#include <cstddef>
#include <vector>

#include "cellfly/geometry/convex_mesh.hpp"
#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry {

/// The coverage C = union of disks cut into convex cells K_l = PowerCell(l) ∩ D_l (the power
/// diagram with weights r_l^2; the Voronoi diagram for equal radii). The cells' union is C.
/// Cell l is station l; its portals (the ConvexMesh rows) are listed counter-clockwise around
/// it, and K_l is bounded by them and by arcs of circle l, which belong to C's boundary: an
/// arc runs between consecutive portals exactly when they meet at corners.
/// A portal (cell_a, cell_b) is the part of the radical axis inside both disks and on the
/// common power-diagram edge; end0 is to the right of the directed line g_a -> g_b, so going
/// counter-clockwise around cell_a visits end0 then end1 (around cell_b: end1 then end0).
/// A station has no cell when its disk duplicates another (same centre and radius within
/// tolerance; `representative` names the one kept) or its power cell is empty.
struct CoverageDecomposition : ConvexMesh {
  std::vector<Disk> disks;
  std::vector<int> representative;  ///< station -> station whose cell stands for it
  std::vector<char> has_cell;       ///< 1 when the station is a vertex of the power diagram
  std::vector<char> isolated;       ///< 1 when the cell is the whole disk, touching no other

  [[nodiscard]] std::size_t station_count() const { return disks.size(); }
  /// Power of p with respect to disk l: |p - g_l|^2 - r_l^2 (negative inside).
  [[nodiscard]] double power(int cell, const Vec2& p) const {
    const Disk& d = disks[static_cast<std::size_t>(cell)];
    return (p - d.center).squaredNorm() - d.radius * d.radius;
  }
  /// The end of portal k met first / last when going counter-clockwise around `cell`.
  [[nodiscard]] bool first_end_is_end0(int k, int cell) const {
    return portals[static_cast<std::size_t>(k)].cell_a == cell;
  }
  /// Bytes held by the arrays (for memory figures).
  [[nodiscard]] std::size_t memory_bytes() const;
};

/// Adds to `cells` (cells whose closure holds p) every cell reached from them through a portal
/// that p lies on (within tol), so that it holds every cell whose closure holds p: a point on a
/// portal is in both its cells, a corner where three circles meet in three or more.
void add_cells_through(const CoverageDecomposition& dec, const Vec2& p, double tol, std::vector<int>& cells);

/// Builds the decomposition with an exact-predicate regular triangulation. Handles any number
/// of disks (0, 1, 2, collinear centres, duplicates, nested and tangent disks); throws
/// std::invalid_argument for a non-finite centre or a negative or non-finite radius.
CoverageDecomposition decompose_coverage(const std::vector<Disk>& disks);

}  // namespace cellfly::geometry
