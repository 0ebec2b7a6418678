#pragma once

#include <memory>
#include <vector>

#include "cellfly/core/global/box_grid.hpp"
#include "cellfly/core/global/global_network.hpp"
#include "cellfly/geometry/bridge_tree.hpp"
#include "cellfly/geometry/merged_mesh.hpp"
#include "cellfly/geometry/navigation_mesh.hpp"
#include "search_strategy.hpp"

namespace cellfly::core::global::detail {

/// The search over the navigation mesh (docs/global.md, "The interval search"): the mesh, its
/// triangles merged into the convex cells searched, their bridge forest and point location.
/// A query is an interval_search between the search cells that hold the ends.
class MeshSearch final : public SearchStrategy {
 public:
  MeshSearch(const geometry::CoverageDecomposition& dec, double tol);

  [[nodiscard]] std::unique_ptr<SearchWorkspace> make_workspace() const override;
  [[nodiscard]] SearchPath shortest_path(const QueryEnds& ends, SearchWorkspace& workspace,
                                         QueryStats& stats) const override;
  [[nodiscard]] std::size_t memory_bytes() const override;

  [[nodiscard]] const geometry::NavigationMesh& navigation_mesh() const { return nav_; }

 private:
  double tol_;
  geometry::NavigationMesh nav_;
  geometry::MergedMesh search_mesh_;
  geometry::BridgeTree bridges_;     // of the search mesh's cells
  BoxGrid grid_;                     // of the navigation mesh's cells
  bool every_end_numbered_ = false;  // every search-mesh portal end has a corner id

  // The navigation-mesh cells whose closure contains p.
  [[nodiscard]] std::vector<int> mesh_cells_at(const Vec2& p) const;
  // The search mesh's cells holding p (merged from the navigation mesh's).
  [[nodiscard]] std::vector<int> search_cells_at(const Vec2& p) const;
};

}  // namespace cellfly::core::global::detail
