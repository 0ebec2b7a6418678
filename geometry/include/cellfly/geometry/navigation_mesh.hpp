#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "cellfly/geometry/convex_mesh.hpp"
#include "cellfly/geometry/coverage_decomposition.hpp"

namespace cellfly::geometry {

/// A convex decomposition of the coverage whose vertices are all corners of its boundary, for
/// the any-angle search. Replacing every boundary arc by its chord leaves a polygonal domain;
/// its constrained Delaunay triangulation gives the triangles, and each chord cuts off a cap
/// (the part of the arc's disk beyond the chord, itself convex). Stations that touch nothing
/// are whole-disk cells. Since no vertex lies inside the coverage, a bundle of straight paths
/// from one point is only ever split by the coverage's boundary.
/// Portals: triangle edges, chords (cap <-> triangle, or cap <-> cap where the domain is
/// flat), and touching points of tangent disks. Every portal end is a corner; vertex ids
/// number the corners.
struct NavigationMesh : ConvexMesh {
  enum class Kind : std::uint8_t { Triangle, Cap, Disk };
  struct Cell {
    Kind kind = Kind::Triangle;
    int station = -1;     ///< cap / disk: the station whose disk it is part of
    double radius = 0.0;  ///< cap / disk: that disk's radius
    /// Triangle: its vertices counter-clockwise. Cap: the chord pts[0] -> pts[1] (the cap lies
    /// to its right) and the disk's centre pts[2]. Disk: the centre pts[2].
    std::array<Vec2, 3> pts{Vec2(0.0, 0.0), Vec2(0.0, 0.0), Vec2(0.0, 0.0)};  // Eigen leaves {} uninitialised
  };
  std::vector<Cell> cells;
  std::vector<Vec2> vertices;  ///< the corners, by vertex id

  /// Whether the closed cell contains p, to within `tol` metres.
  [[nodiscard]] bool contains(int cell, const Vec2& p, double tol) const;
  /// Axis-aligned bounding box (min, max) of the cell.
  [[nodiscard]] std::pair<Vec2, Vec2> bounds(int cell) const;
  [[nodiscard]] std::size_t memory_bytes() const {
    return ConvexMesh::memory_bytes() + cells.capacity() * sizeof(Cell) + vertices.capacity() * sizeof(Vec2);
  }
};

/// Builds the navigation mesh of a decomposition (CGAL constrained Delaunay triangulation).
/// Throws std::logic_error if the boundary's chords do not form closed, non-crossing cycles
/// (only possible for configurations degenerate within the tolerance).
NavigationMesh build_navigation_mesh(const CoverageDecomposition& decomposition);

}  // namespace cellfly::geometry
