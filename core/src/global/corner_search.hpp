#pragma once

#include <utility>
#include <vector>

#include "cellfly/core/global/global_network.hpp"
#include "cellfly/core/global/landmarks.hpp"
#include "cellfly/geometry/corner_graph.hpp"
#include "search_path.hpp"

namespace cellfly::core::global::detail {

/// One start-goal search over the corner graph: A* from the start's taut corners to the goal's,
/// with the larger of the straight-line and the landmark bounds. The caller has checked that
/// the straight segment start -> goal leaves the coverage and that a path exists.
struct CornerSearchInput {
  const geometry::CornerGraph* graph = nullptr;
  const Landmarks* landmarks = nullptr;  ///< optional
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  std::vector<std::pair<int, double>> start_corners;  ///< corners the start sees tautly, and how far
  std::vector<std::pair<int, double>> goal_corners;   ///< likewise for the goal
  std::vector<std::pair<int, double>> goal_seen;      ///< every corner the goal sees (for the landmarks' D(l, goal))
  double tol = 1e-9;  ///< length tolerance (repeated bends closer than this are merged)
};

SearchPath corner_search(const CornerSearchInput& input, QueryStats& stats);

}  // namespace cellfly::core::global::detail
