#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "cellfly/geometry/vec2.hpp"

namespace cellfly::geometry {

/// The segment shared by two neighbouring convex cells (one point where cells only touch).
/// An end is a corner when it lies on the boundary of the coverage: a crossing point of two
/// circles, where a shortest path may bend. Otherwise it is interior to the coverage.
struct Portal {
  int cell_a = -1;
  int cell_b = -1;
  Vec2 end0{0.0, 0.0};
  Vec2 end1{0.0, 0.0};
  bool corner0 = false;
  bool corner1 = false;
  bool bridge = false;  ///< removing it disconnects the cells (set from a BridgeTree, for the search)
  int vertex0 = -1;     ///< id of the corner at end0 shared by every portal ending there, or -1
  int vertex1 = -1;

  [[nodiscard]] int other(int cell) const { return cell == cell_a ? cell_b : cell_a; }
  /// end0 + s (end1 - end0), exactly end0 / end1 at s = 0 / 1.
  [[nodiscard]] Vec2 point(double s) const {
    if (s <= 0.0) return end0;
    if (s >= 1.0) return end1;
    return end0 + s * (end1 - end0);
  }
  [[nodiscard]] double length() const { return (end1 - end0).norm(); }
};

/// Convex cells joined by portals, with each cell's portals in compressed rows.
struct ConvexMesh {
  std::vector<Portal> portals;
  std::vector<int> portal_offsets;  ///< portals of cell c: portal_ids[offsets[c] .. offsets[c+1])
  std::vector<int> portal_ids;
  std::vector<int> through_counts;  ///< after order_dead_ends_last: portals of c into cells with another portal

  [[nodiscard]] std::size_t cell_count() const { return portal_offsets.empty() ? 0 : portal_offsets.size() - 1; }
  [[nodiscard]] std::span<const int> portals_of(int cell) const {
    const auto b = static_cast<std::size_t>(portal_offsets[static_cast<std::size_t>(cell)]);
    const auto e = static_cast<std::size_t>(portal_offsets[static_cast<std::size_t>(cell) + 1]);
    return {portal_ids.data() + b, e - b};
  }
  /// The first portals of c's row: those into cells that have another portal (a path entering a
  /// cell with a single portal could only come back out the same way). The whole row until
  /// order_dead_ends_last has run.
  [[nodiscard]] std::span<const int> through_portals_of(int cell) const {
    const std::span<const int> row = portals_of(cell);
    return through_counts.empty() ? row
                                  : row.first(static_cast<std::size_t>(through_counts[static_cast<std::size_t>(cell)]));
  }
  /// Fills the rows from `portals` (in portal order) for `cells` cells.
  void index_portals(std::size_t cells);
  /// Puts each row's portals into dead-end cells last and counts the others (through_counts).
  void order_dead_ends_last();
  [[nodiscard]] std::size_t memory_bytes() const {
    return portals.capacity() * sizeof(Portal) +
           (portal_offsets.capacity() + portal_ids.capacity() + through_counts.capacity()) * sizeof(int);
  }
};

}  // namespace cellfly::geometry
