#include "cellfly/geometry/convex_mesh.hpp"

#include <algorithm>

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

void ConvexMesh::order_dead_ends_last() {
  through_counts.assign(cell_count(), 0);
  std::vector<int> dead;
  for (std::size_t c = 0; c < cell_count(); ++c) {
    const auto cell = static_cast<int>(c);
    const auto b = portal_ids.begin() + portal_offsets[c];
    const auto e = portal_ids.begin() + portal_offsets[c + 1];
    // Order kept within each part (std::stable_partition would allocate once per row).
    dead.clear();
    auto out = b;
    for (auto it = b; it != e; ++it) {
      if (portals_of(portals[static_cast<std::size_t>(*it)].other(cell)).size() > 1) {
        *out++ = *it;
      } else {
        dead.push_back(*it);
      }
    }
    through_counts[c] = static_cast<int>(out - b);
    std::copy(dead.begin(), dead.end(), out);
  }
}

}  // namespace cellfly::geometry
