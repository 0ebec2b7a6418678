#pragma once

#include <cstddef>
#include <vector>

#include "cellfly/geometry/convex_mesh.hpp"
#include "cellfly/geometry/navigation_mesh.hpp"

namespace cellfly::geometry {

/// The navigation mesh with neighbouring triangles merged into larger convex polygons, for a
/// search that crosses fewer cells. Greedy, in the manner of Hertel and Mehlhorn (1983): a
/// portal between two triangles' polygons is removed when the union stays strictly convex at
/// both of its ends and has at most `max_corners` vertices (bounding the portals a search
/// expansion must test). Caps and whole-disk cells are kept as they are. Every cell is still
/// convex and every portal keeps its ends and vertex ids, so the mesh serves the same search.
struct MergedMesh {
  ConvexMesh mesh;
  std::vector<int> cell_of;  ///< navigation-mesh cell -> cell of `mesh`

  [[nodiscard]] std::size_t memory_bytes() const { return mesh.memory_bytes() + cell_of.capacity() * sizeof(int); }
};

MergedMesh merge_convex_cells(const NavigationMesh& nav, std::size_t max_corners = 12);

}  // namespace cellfly::geometry
