#pragma once

#include <array>
#include <vector>

#include "cellfly/geometry/corner_graph.hpp"

namespace cellfly::core::global {

/// What the corner search reads of a corner, in one place (two to a cache line): a search
/// touches a few of its corners' fields scattered over the whole graph, and each separate array
/// cost a cache miss of its own.
struct CornerRecord {
  geometry::Vec2 position{0.0, 0.0};
  /// The power-cell components of its two cells ({-1, -1}: more than two cells meet there, and
  /// the corner is always entered).
  std::array<int, 2> components{-1, -1};
  int edges_begin = 0;      ///< its edges are graph.edges[edges_begin .. the next record's)
  float free_angle = 0.0F;  ///< graph.free_angle
};

/// One record per corner of `graph`, and one more that ends the last corner's edges;
/// components[c] as in CornerRecord.
std::vector<CornerRecord> corner_records(const geometry::CornerGraph& graph,
                                         const std::vector<std::array<int, 2>>& components);

}  // namespace cellfly::core::global
