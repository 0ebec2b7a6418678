#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "cellfly/core/global/global_network.hpp"
#include "cellfly/geometry/corner_graph.hpp"
#include "corner_record.hpp"
#include "landmarks.hpp"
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

/// The corner search's storage, reused by successive searches: valid where a corner's stamp is
/// the current search's, so that a search neither allocates nor clears it.
struct CornerSearchWorkspace {
  struct Label {
    double g;
    double h;    // the bound at the corner (g + h is its key, as last pushed)
    int parent;  // previous corner, -1 for the start
    std::uint32_t stamp;
    float arrival;  // the direction of the last leg, from the x axis
  };
  std::vector<Label> labels;
  std::vector<double> to_goal;  // |corner goal| for the goal's corners (valid where goal_stamp matches)
  std::vector<std::uint32_t> goal_stamp;
  std::uint32_t stamp = 0;

  /// Starts a search over a graph of `corners` corners (sizing the storage when needed).
  void begin(std::size_t corners);
};

SearchPath corner_search(const CornerSearchInput& input, CornerSearchWorkspace& workspace, QueryStats& stats);

}  // namespace cellfly::core::global::detail
