#pragma once

#include <cstddef>
#include <vector>

#include "cellfly/core/global/cell_locator.hpp"
#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"
#include "cellfly/geometry/coverage_decomposition.hpp"

namespace cellfly::core::global {

/// What one query did (for benchmarks and tests).
struct QueryStats {
  long nodes_generated = 0;  ///< search nodes (root, interval) created
  long nodes_expanded = 0;   ///< nodes whose successors were computed
  long nodes_pushed = 0;     ///< nodes put on the open list
  long nodes_pruned = 0;     ///< dropped because their root was reached more cheaply
};

/// The exact shortest path inside the union of coverage disks, for many queries on one
/// network. Construction decomposes the coverage into convex power cells with portals
/// (geometry::decompose_coverage), labels connected components and builds point location;
/// each query is an any-angle interval search over the portals (docs/global.md):
/// search nodes are a root (start or a corner of the union) and an interval of a portal
/// seen from it; successors are projected through the convex next cell and turn only at
/// interval ends that are corners; A* with the admissible distance root -> interval -> goal
/// stops at the first goal cell taken off the open list, with the exact optimum.
class GlobalNetwork {
 public:
  explicit GlobalNetwork(const std::vector<Disk>& disks, UavParams uav = {});
  explicit GlobalNetwork(const Scenario& scenario);

  /// Shortest start -> goal path: length, waypoints (start, every portal crossing, goal),
  /// nearest-GBS (least power) association sequence and its handover points. Infeasible
  /// pairs get the status AssociationGraph::feasibility would give.
  [[nodiscard]] PlanResult query(const Vec2& start, const Vec2& goal, QueryStats* stats = nullptr) const;

  /// The cells whose closure contains p (empty when p is not covered).
  [[nodiscard]] std::vector<int> cells_at(const Vec2& p) const;

  [[nodiscard]] const geometry::CoverageDecomposition& decomposition() const { return dec_; }
  [[nodiscard]] int component(int cell) const { return component_[static_cast<std::size_t>(cell)]; }
  /// Bytes held by the preprocessed structures.
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  geometry::CoverageDecomposition dec_;
  CellLocator locator_;
  std::vector<int> component_;
  UavParams uav_;
  double tol_ = 0.0;  // length tolerance of the predicates, metres
};

}  // namespace cellfly::core::global
