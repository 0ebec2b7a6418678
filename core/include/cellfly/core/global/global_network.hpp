#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cellfly/core/global/box_grid.hpp"
#include "cellfly/core/global/query_workspace.hpp"
#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"
#include "cellfly/geometry/coverage_decomposition.hpp"
#include "cellfly/geometry/navigation_mesh.hpp"

namespace cellfly::core::global {

/// What one query did (for benchmarks and tests).
struct QueryStats {
  bool straight = false;     ///< answered by the straight segment, without search
  long nodes_generated = 0;  ///< search nodes (root, interval) created, both directions
  long nodes_expanded = 0;   ///< nodes whose successors were computed
  long nodes_pushed = 0;     ///< nodes put on the open list
  long nodes_pruned = 0;     ///< dropped as dominated (root reached more cheaply, or seen)
  long nodes_off_path = 0;   ///< not entered: in components off the bridge forest's path
};

/// Which search a network's queries use (docs/global.md).
struct GlobalOptions {
  enum class Search {
    Automatic,  ///< the corner graph where it is sparse (its build stays within the budget), else intervals
    Intervals,  ///< the interval search over the navigation mesh
    Corners,    ///< the corner graph, whatever its build costs
  };
  Search search = Search::Automatic;
  /// Automatic: give up the corner graph once its sweeps follow more cones than this per corner.
  double max_sweep_steps_per_corner = 160.0;
  /// Landmark bounds for the corner graph's search: this many (0: the straight line only), or
  /// when unset as many as landmark_budget allows.
  std::optional<std::size_t> landmarks;
  double landmark_budget = 62.5e6;  ///< edge scans for the sweeps and the landmarks together
  /// No landmarks on graphs with fewer corners (their searches are short without them).
  std::size_t landmarks_from_corners = 4096;
};

/// The exact shortest path inside the union of coverage disks, for many queries on one
/// network. Construction (docs/global.md) decomposes the coverage into convex power cells
/// K_l = PowerCell(l) ∩ D_l with portals on shared radical-axis segments
/// (geometry::decompose_coverage: the nearest-GBS association, connected components and the
/// coverage boundary's corners) and builds point location for them; then one of two searches:
///  - where the coverage is sparse enough (GlobalOptions), the corner graph
///    (geometry::build_corner_graph): the taut segments between corners of the boundary that
///    stay in the coverage, found by visibility sweeps through the power cells, with landmark
///    distances over it and the power cells' bridge forest. A query sweeps the corners the
///    start and the goal see and runs A* between them with landmark bounds;
///  - else the navigation mesh (geometry::build_navigation_mesh): convex cells whose vertices
///    are all corners of the boundary, merged into larger convex polygons for the search
///    (geometry::merge_convex_cells), with their bridge forest and point location. A query is
///    an any-angle interval search over the mesh's portals from the start and from the goal at
///    once, which stops when the two directions' least keys add up to the best meeting.
/// Either way a query skips the components off the bridge forest's path between its start and
/// goal, and the path found is walked through the power cells for its association.
class GlobalNetwork {
 public:
  explicit GlobalNetwork(const std::vector<Disk>& disks, UavParams uav = {}, const GlobalOptions& options = {});
  explicit GlobalNetwork(const Scenario& scenario, const GlobalOptions& options = {});
  ~GlobalNetwork();
  GlobalNetwork(GlobalNetwork&&) noexcept;
  GlobalNetwork& operator=(GlobalNetwork&&) noexcept;
  GlobalNetwork(const GlobalNetwork&) = delete;
  GlobalNetwork& operator=(const GlobalNetwork&) = delete;

  /// Shortest start -> goal path: length, waypoints (start, every portal crossing, goal),
  /// nearest-GBS (least power) association sequence and its handover points. Infeasible
  /// pairs get the status AssociationGraph::feasibility would give.
  /// Every answer's path is checked leg by leg against its serving disks; where that check or
  /// another internal consistency check fails (or the network could not be built), the answer
  /// is the exact `visibility` method's, counted in `stats.fallbacks`.
  /// `workspace` must have been made for this network (QueryWorkspace); it is the only state
  /// the query writes.
  [[nodiscard]] PlanResult query(const Vec2& start, const Vec2& goal, QueryWorkspace& workspace,
                                 QueryStats* stats = nullptr) const;
  /// The same with a workspace made for this one query: for a single query; for many, keep a
  /// QueryWorkspace (making one costs about as much as a query).
  [[nodiscard]] PlanResult query(const Vec2& start, const Vec2& goal, QueryStats* stats = nullptr) const;
  /// Whether the network could not be built (queries then all fall back to `visibility`), and why.
  [[nodiscard]] bool degenerate() const { return !degenerate_reason_.empty(); }
  [[nodiscard]] const std::string& degenerate_reason() const { return degenerate_reason_; }

  /// The power cells whose closure contains p (empty when p is not covered).
  [[nodiscard]] std::vector<int> cells_at(const Vec2& p) const;

  [[nodiscard]] const geometry::CoverageDecomposition& decomposition() const { return dec_; }
  /// Whether queries search the corner graph (else the navigation mesh).
  [[nodiscard]] bool uses_corner_graph() const;
  /// The navigation mesh the queries search (null when they search the corner graph).
  [[nodiscard]] const geometry::NavigationMesh* mesh() const;
  [[nodiscard]] int component(int cell) const { return component_[static_cast<std::size_t>(cell)]; }
  /// Bytes held by the preprocessed structures.
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  friend class QueryWorkspace;
  geometry::CoverageDecomposition dec_;
  BoxGrid power_grid_;
  std::vector<int> component_;
  UavParams uav_;
  double tol_ = 0.0;                                      // length tolerance of the predicates, metres
  std::vector<Disk> disks_;                               // as given, for the fallback; released once dec_ holds them
  std::string degenerate_reason_;                         // non-empty when the build failed a consistency check
  std::unique_ptr<const detail::SearchStrategy> search_;  // the search built (none when degenerate)

  void build(const GlobalOptions& options);
  [[nodiscard]] const std::vector<Disk>& all_disks() const;
  [[nodiscard]] PlanResult exact_query(const Vec2& start, const Vec2& goal, detail::SearchWorkspace& workspace,
                                       QueryStats& stats) const;
  [[nodiscard]] PlanResult fallback_query(const Vec2& start, const Vec2& goal) const;
  // Whether every leg of a planned path lies in its serving disk (within the slack).
  [[nodiscard]] bool legs_in_their_disks(const PlanResult& result) const;
  void associate(const std::vector<Vec2>& bends, const std::vector<int>& start_cells, PlanResult& result) const;
};

}  // namespace cellfly::core::global
