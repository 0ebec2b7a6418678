#include "cellfly/geometry/convex_mesh.hpp"

namespace cellfly::geometry {

void ConvexMesh::index_portals(std::size_t cells) {
  portal_offsets.assign(cells + 1, 0);
  for (const Portal& p : portals) {
    ++portal_offsets[static_cast<std::size_t>(p.cell_a) + 1];
    ++portal_offsets[static_cast<std::size_t>(p.cell_b) + 1];
  }
  for (std::size_t i = 0; i < cells; ++i) portal_offsets[i + 1] += portal_offsets[i];
  portal_ids.assign(static_cast<std::size_t>(portal_offsets.back()), -1);
  std::vector<int> fill(portal_offsets.begin(), portal_offsets.end() - 1);
  for (std::size_t k = 0; k < portals.size(); ++k) {
    for (int c : {portals[k].cell_a, portals[k].cell_b}) {
      portal_ids[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = static_cast<int>(k);
    }
  }
}

}  // namespace cellfly::geometry
