#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "cellfly/geometry/convex_mesh.hpp"

namespace cellfly::geometry {

/// The 2-edge-connected components of a mesh's cell graph (cells joined by portals) and the
/// forest they form joined by the bridges (portals whose removal disconnects the cells).
/// A shortest path never crosses a bridge twice (the stretch between the two crossings could
/// be replaced by the segment of the portal between them), so it stays in the components on
/// the forest's path between the start's component and the goal's.
struct BridgeTree {
  std::vector<char> bridge;    ///< portal -> 1 when it is a bridge
  std::vector<int> component;  ///< cell -> its 2-edge-connected component
  std::vector<int> parent;     ///< component -> its parent in the forest (-1 at a root)
  std::vector<int> depth;      ///< component -> depth below its tree's root

  [[nodiscard]] std::size_t component_count() const { return parent.size(); }
  [[nodiscard]] std::size_t memory_bytes() const {
    return bridge.capacity() + (component.capacity() + parent.capacity() + depth.capacity()) * sizeof(int);
  }
};

BridgeTree bridge_tree(const ConvexMesh& mesh);
/// Sets each portal's `bridge` flag from the tree (built from the same mesh).
void mark_bridges(const BridgeTree& tree, ConvexMesh& mesh);

/// Marks (mark[c] = stamp) every component on the forest path between each of `from` and
/// each of `to` (components of cells); components in different trees are not joined.
void mark_paths(const BridgeTree& tree, std::span<const int> from, std::span<const int> to,
                std::vector<std::uint32_t>& mark, std::uint32_t stamp);

}  // namespace cellfly::geometry
