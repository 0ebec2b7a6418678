#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "cellfly/core/global/global_network.hpp"
#include "search_path.hpp"

namespace cellfly::core::global::detail {

/// What a strategy's queries reuse from one to the next (QueryWorkspace holds one).
class SearchWorkspace {
 public:
  virtual ~SearchWorkspace() = default;
};

/// A query as the network hands it to its search: the ends, which do not see each other (the
/// straight segment leaves the coverage), and the power cells whose closure holds each (the
/// least-power one first), in one connected component.
struct QueryEnds {
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  const std::vector<int>& start_cells;
  const std::vector<int>& goal_cells;
};

/// One of GlobalNetwork's two searches (the corner graph's, CornerGraphSearch, or the
/// navigation mesh's, MeshSearch) with what it preprocessed.
class SearchStrategy {
 public:
  virtual ~SearchStrategy() = default;
  /// Storage for this search's queries, set up (touched) for its structures' sizes.
  [[nodiscard]] virtual std::unique_ptr<SearchWorkspace> make_workspace() const = 0;
  /// The shortest path between the ends, as its bends. `workspace` is one this strategy made.
  /// Throws std::logic_error where the search misses the path that must exist (a defect).
  [[nodiscard]] virtual SearchPath shortest_path(const QueryEnds& ends, SearchWorkspace& workspace,
                                                 QueryStats& stats) const = 0;
  [[nodiscard]] virtual std::size_t memory_bytes() const = 0;
};

}  // namespace cellfly::core::global::detail
