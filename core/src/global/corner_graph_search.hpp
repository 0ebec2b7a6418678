#pragma once

#include <memory>
#include <vector>

#include "cellfly/core/global/global_network.hpp"
#include "cellfly/geometry/bridge_tree.hpp"
#include "cellfly/geometry/corner_graph.hpp"
#include "corner_record.hpp"
#include "landmarks.hpp"
#include "search_strategy.hpp"

namespace cellfly::core::global::detail {

/// The search over the corner graph (docs/global.md, "The corner graph"): the graph, its
/// landmarks, the power cells' bridge forest and what the search reads of each corner. A query
/// sweeps the corners the start and the goal see and runs corner_search between them.
class CornerGraphSearch final : public SearchStrategy {
 public:
  /// The search over `dec`, or null where options.search is Automatic and the graph's sweeps
  /// exceed its budget.
  static std::unique_ptr<CornerGraphSearch> build(const geometry::CoverageDecomposition& dec, double tol,
                                                  const GlobalOptions& options);

  [[nodiscard]] std::unique_ptr<SearchWorkspace> make_workspace() const override;
  [[nodiscard]] SearchPath shortest_path(const QueryEnds& ends, SearchWorkspace& workspace,
                                         QueryStats& stats) const override;
  [[nodiscard]] std::size_t memory_bytes() const override;

 private:
  CornerGraphSearch(const geometry::CoverageDecomposition& dec, double tol, geometry::CornerGraph graph,
                    const GlobalOptions& options);

  double tol_;
  geometry::CornerGraph graph_;
  Landmarks landmarks_;
  geometry::BridgeTree bridges_;  // of the power cells
  // What the search reads of each corner, with the components of the corner's two cells,
  // {-1, -1} where more than two cells meet at it (three circles through one point; such a
  // corner is always entered).
  std::vector<CornerRecord> records_;
};

}  // namespace cellfly::core::global::detail
