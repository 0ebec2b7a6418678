#pragma once

#include <vector>

#include "cellfly/core/global/global_network.hpp"

namespace cellfly::core::global::detail {

/// One start-goal search over a decomposition. The start and goal cells are every cell whose
/// closure contains the point; the caller has checked that both exist in one component.
struct SearchInput {
  const geometry::CoverageDecomposition* decomposition = nullptr;
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  std::vector<int> start_cells;
  std::vector<int> goal_cells;
  double tol = 1e-9;  ///< length tolerance of the predicates
  std::size_t max_nodes = 4000000;  ///< LimitError beyond (about 300 MB of nodes)
};

struct SearchPath {
  bool found = false;
  double length = 0.0;       ///< the optimum (f of the goal node)
  std::vector<int> cells;    ///< cells crossed, in order: the association sequence
  std::vector<Vec2> points;  ///< start, the crossing of each portal, goal (cells.size() + 1)
};

SearchPath interval_search(const SearchInput& input, QueryStats& stats);

}  // namespace cellfly::core::global::detail
