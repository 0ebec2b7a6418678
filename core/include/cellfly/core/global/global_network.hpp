#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cellfly/core/global/box_grid.hpp"
#include "cellfly/core/global/corner_record.hpp"
#include "cellfly/core/global/landmarks.hpp"
#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"
#include "cellfly/geometry/bridge_tree.hpp"
#include "cellfly/geometry/corner_graph.hpp"
#include "cellfly/geometry/coverage_decomposition.hpp"
#include "cellfly/geometry/merged_mesh.hpp"
#include "cellfly/geometry/navigation_mesh.hpp"

namespace cellfly::core::global {

namespace detail {
struct SearchPath;
}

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
  /// when unset as many as landmark_budget allows (automatic_landmark_count).
  std::optional<std::size_t> landmarks;
  double landmark_budget = 62.5e6;  ///< edge scans for the sweeps and the landmarks together
  /// No landmarks on graphs with fewer corners (their searches are short without them).
  std::size_t landmarks_from_corners = 4096;
};

/// The exact shortest path inside the union of coverage disks, for many queries on one
/// network. Construction (docs/global.md):
///  - decomposes the coverage into convex power cells K_l = PowerCell(l) ∩ D_l with portals
///    on shared radical-axis segments (geometry::decompose_coverage): the nearest-GBS
///    association, connected components and the coverage boundary's corners;
///  - builds the navigation mesh (geometry::build_navigation_mesh): convex cells whose
///    vertices are all corners of the boundary, and merges its triangles into larger convex
///    polygons for the search (geometry::merge_convex_cells), and the bridge forest of the
///    search cells' 2-edge-connected components (geometry::bridge_tree), so that a query skips
///    the components off the forest path between its start and goal;
///  - builds point location for both.
/// or, where the coverage is sparse enough (GlobalOptions), instead of the meshes:
///  - the corner graph (geometry::build_corner_graph): the taut segments between corners of the
///    boundary that stay in the coverage, found by visibility sweeps through the power cells,
///    with landmark distances over it (choose_landmarks) and the power cells' bridge forest.
/// With the meshes, a query is an any-angle interval search over the navigation mesh's portals,
/// from the start and from the goal at once: search nodes are a root (start, goal or corner) and
/// an interval of a portal it sees; successors are projected through the convex next cell and
/// turn only at corners; the two directions meet on portals both reach, and stop when their
/// least keys (admissible, with the average potential of the two ends) add up to the best
/// meeting, which is then the optimum. With the corner graph, a query sweeps the corners the
/// start and the goal see and runs A* between them with landmark bounds. Either way the path
/// found is walked through the power cells for its association.
class GlobalNetwork {
 public:
  explicit GlobalNetwork(const std::vector<Disk>& disks, UavParams uav = {}, const GlobalOptions& options = {});
  explicit GlobalNetwork(const Scenario& scenario, const GlobalOptions& options = {});

  /// Shortest start -> goal path: length, waypoints (start, every portal crossing, goal),
  /// nearest-GBS (least power) association sequence and its handover points. Infeasible
  /// pairs get the status AssociationGraph::feasibility would give.
  /// Every answer's path is checked leg by leg against its serving disks; where that check or
  /// another internal consistency check fails (or the network could not be built), the answer
  /// is the exact `visibility` method's, counted in `stats.fallbacks`.
  [[nodiscard]] PlanResult query(const Vec2& start, const Vec2& goal, QueryStats* stats = nullptr) const;
  /// Whether the network could not be built (queries then all fall back to `visibility`), and why.
  [[nodiscard]] bool degenerate() const { return !degenerate_reason_.empty(); }
  [[nodiscard]] const std::string& degenerate_reason() const { return degenerate_reason_; }

  /// Sets up the calling thread's search storage (the corner search's or the interval
  /// search's), which its first query would otherwise touch for the first time (about 13 MB on
  /// hex1000 at L = 100,000: as long as a whole query). The constructor does so for its own
  /// thread; threads that share a network may call it first.
  void prepare_thread() const;
  /// The power cells whose closure contains p (empty when p is not covered).
  [[nodiscard]] std::vector<int> cells_at(const Vec2& p) const;
  /// The navigation-mesh cells whose closure contains p (none when the corner graph is used).
  [[nodiscard]] std::vector<int> mesh_cells_at(const Vec2& p) const;

  [[nodiscard]] const geometry::CoverageDecomposition& decomposition() const { return dec_; }
  /// The navigation mesh (empty when the corner graph is used).
  [[nodiscard]] const geometry::NavigationMesh& mesh() const { return nav_; }
  /// Whether queries search the corner graph (else the navigation mesh).
  [[nodiscard]] bool uses_corner_graph() const { return corners_.has_value(); }
  [[nodiscard]] const Landmarks& landmarks() const { return landmarks_; }
  [[nodiscard]] int component(int cell) const { return component_[static_cast<std::size_t>(cell)]; }
  /// Bytes held by the preprocessed structures.
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  geometry::CoverageDecomposition dec_;
  std::optional<geometry::CornerGraph> corners_;
  Landmarks landmarks_;
  geometry::NavigationMesh nav_;
  geometry::MergedMesh search_mesh_;
  geometry::BridgeTree bridges_;  // of the search's cells: the search mesh's, or the power cells with the corner graph
  // With the corner graph: what its search reads of each corner (corner_record.hpp), with the
  // components of the corner's two cells, {-1, -1} where more than two cells meet at it (three
  // circles through one point; such a corner is always entered).
  std::vector<CornerRecord> corner_records_;
  BoxGrid power_grid_;
  BoxGrid mesh_grid_;
  std::vector<int> component_;
  UavParams uav_;
  double tol_ = 0.0;                 // length tolerance of the predicates, metres
  bool every_end_numbered_ = false;  // every search-mesh portal end has a corner id
  std::vector<Disk> disks_;          // as given, for the fallback; released once dec_ holds them
  [[nodiscard]] const std::vector<Disk>& all_disks() const;
  std::string degenerate_reason_;  // non-empty when the build failed a consistency check

  void build(const GlobalOptions& options);
  [[nodiscard]] PlanResult exact_query(const Vec2& start, const Vec2& goal, QueryStats& stats) const;
  [[nodiscard]] PlanResult fallback_query(const Vec2& start, const Vec2& goal) const;
  // Whether every leg of a planned path lies in its serving disk (within the slack).
  [[nodiscard]] bool legs_in_their_disks(const PlanResult& result) const;

  // The search mesh's cells holding p (merged from the navigation mesh's).
  [[nodiscard]] std::vector<int> search_cells_at(const Vec2& p) const;
  void associate(const std::vector<Vec2>& bends, const std::vector<int>& start_cells, PlanResult& result) const;
  // Marks the components a shortest path between cells `from` and cells `to` may use (those on
  // the bridge forest's path between theirs); returns the marks and their stamp (per thread).
  [[nodiscard]] std::pair<const std::uint32_t*, std::uint32_t> mark_allowed(const std::vector<int>& from,
                                                                            const std::vector<int>& to) const;
  // The shortest path by the corner graph (start and goal do not see each other).
  [[nodiscard]] detail::SearchPath corner_path(const Vec2& start, const Vec2& goal, const std::vector<int>& start_cells,
                                               const std::vector<int>& goal_cells, QueryStats& stats) const;
};

}  // namespace cellfly::core::global
