#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry {

/// The shared boundary of two neighbouring cells K_a, K_b: the segment of their radical axis
/// that lies inside both disks and on their common power-diagram edge (one point for tangent
/// disks). An end is a corner when it is a crossing point of the two circles: a point of the
/// union's boundary where a shortest path may bend. Otherwise it is a power-diagram vertex
/// inside the coverage.
struct Portal {
  int cell_a = -1;
  int cell_b = -1;
  Vec2 end0{0.0, 0.0};  ///< end to the right of the directed line centre a -> centre b
  Vec2 end1{0.0, 0.0};  ///< end to the left
  bool corner0 = false;
  bool corner1 = false;

  [[nodiscard]] int other(int cell) const { return cell == cell_a ? cell_b : cell_a; }
  /// end0 + s (end1 - end0), exactly end0 / end1 at s = 0 / 1.
  [[nodiscard]] Vec2 point(double s) const {
    if (s <= 0.0) return end0;
    if (s >= 1.0) return end1;
    return end0 + s * (end1 - end0);
  }
  [[nodiscard]] double length() const { return (end1 - end0).norm(); }
};

/// The coverage C = union of disks cut into convex cells K_l = PowerCell(l) ∩ D_l (the power
/// diagram with weights r_l^2; the Voronoi diagram for equal radii). The cells' union is C;
/// every K_l is bounded by its portals and by arcs of circle l that belong to C's boundary.
/// Cell l is station l. A station has no cell when its disk duplicates another (same centre
/// and radius within tolerance; `representative` names the one kept) or its power cell is
/// empty (the disk is covered by the others).
struct CoverageDecomposition {
  std::vector<Disk> disks;
  std::vector<int> representative;  ///< station -> station whose cell stands for it
  std::vector<char> has_cell;       ///< 1 when the station is a vertex of the power diagram
  std::vector<Portal> portals;
  std::vector<int> portal_offsets;  ///< CSR: portals of cell l are portal_ids[offsets[l]..offsets[l+1])
  std::vector<int> portal_ids;

  [[nodiscard]] std::size_t cell_count() const { return disks.size(); }
  [[nodiscard]] std::span<const int> portals_of(int cell) const {
    const auto b = static_cast<std::size_t>(portal_offsets[static_cast<std::size_t>(cell)]);
    const auto e = static_cast<std::size_t>(portal_offsets[static_cast<std::size_t>(cell) + 1]);
    return {portal_ids.data() + b, e - b};
  }
  /// Power of p with respect to disk l: |p - g_l|^2 - r_l^2 (negative inside).
  [[nodiscard]] double power(int cell, const Vec2& p) const {
    const Disk& d = disks[static_cast<std::size_t>(cell)];
    return (p - d.center).squaredNorm() - d.radius * d.radius;
  }
  /// Bytes held by the arrays (for memory figures).
  [[nodiscard]] std::size_t memory_bytes() const;
};

/// Builds the decomposition with an exact-predicate regular triangulation. Handles any number
/// of disks (0, 1, 2, collinear centres, duplicates, nested and tangent disks); throws
/// std::invalid_argument for a non-finite centre or a negative or non-finite radius.
CoverageDecomposition decompose_coverage(const std::vector<Disk>& disks);

}  // namespace cellfly::geometry
