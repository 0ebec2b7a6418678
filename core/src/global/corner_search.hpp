#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "cellfly/core/global/corner_record.hpp"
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
  /// The graph's corner_records (positions, components, edge ranges, free angles), and the
  /// components a path may use (allowed[] equal to allowed_stamp: geometry::mark_paths; null:
  /// all); a corner is entered only when both its components are allowed.
  const CornerRecord* records = nullptr;
  const std::uint32_t* allowed = nullptr;
  std::uint32_t allowed_stamp = 0;
  double tol = 1e-9;  ///< length tolerance (repeated bends closer than this are merged)
};

SearchPath corner_search(const CornerSearchInput& input, QueryStats& stats);

/// Sets up the calling thread's search storage for a graph of `corners` corners (else its
/// first search pays for touching it: about a millisecond per megabyte on a fresh page).
void prepare_corner_search(std::size_t corners);

}  // namespace cellfly::core::global::detail
