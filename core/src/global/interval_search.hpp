#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cellfly/core/global/global_network.hpp"
#include "cellfly/geometry/convex_mesh.hpp"
#include "interval_search_workspace.hpp"
#include "search_path.hpp"

namespace cellfly::core::global::detail {

/// One start-goal search over a mesh of convex cells whose portal ends flagged as corners are
/// the only places a path may bend, run from the start and from the goal until the two meet
/// on a portal in a way no open node can beat. The start and goal cells are every cell whose
/// closure contains the point; the caller has checked that a path exists and that no one
/// cell holds both points.
struct SearchInput {
  const geometry::ConvexMesh* mesh = nullptr;
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  std::vector<int> start_cells;
  std::vector<int> goal_cells;
  std::size_t vertex_count = 0;     ///< corner ids of the mesh's portals are below this
  bool every_end_numbered = false;  ///< no portal end lacks a corner id (smaller per-query storage)
  double tol = 1e-9;                ///< length tolerance of the predicates
  std::size_t max_nodes = 4000000;  ///< LimitError beyond, in either direction (about 300 MB of nodes)
  /// Optional: cell -> 2-edge-connected component, and the components a path may use (those
  /// whose allowed[] entry equals allowed_stamp: geometry::mark_paths); others are not entered.
  const int* component = nullptr;
  const std::uint32_t* allowed = nullptr;
  std::uint32_t allowed_stamp = 0;
};

SearchPath interval_search(const SearchInput& input, IntervalSearchWorkspace& workspace, QueryStats& stats);

}  // namespace cellfly::core::global::detail
