#include "mesh_search.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "interval_search.hpp"
#include "path_components.hpp"

namespace cellfly::core::global::detail {

namespace {

struct MeshWorkspace final : SearchWorkspace {
  PathComponents components;
  IntervalSearchWorkspace search;
};

std::vector<std::pair<Vec2, Vec2>> mesh_boxes(const geometry::NavigationMesh& nav) {
  std::vector<std::pair<Vec2, Vec2>> boxes;
  boxes.reserve(nav.cells.size());
  for (std::size_t c = 0; c < nav.cells.size(); ++c) boxes.push_back(nav.bounds(static_cast<int>(c)));
  return boxes;
}

}  // namespace

MeshSearch::MeshSearch(const geometry::CoverageDecomposition& dec, double tol)
    : tol_(tol), nav_(geometry::build_navigation_mesh(dec)) {
  search_mesh_ = geometry::merge_convex_cells(nav_);
  bridges_ = geometry::bridge_tree(search_mesh_.mesh);
  grid_ = BoxGrid(mesh_boxes(nav_), tol_);
  every_end_numbered_ = std::all_of(search_mesh_.mesh.portals.begin(), search_mesh_.mesh.portals.end(),
                                    [](const geometry::Portal& p) { return p.vertex0 >= 0 && p.vertex1 >= 0; });
  geometry::mark_bridges(bridges_, search_mesh_.mesh);
}

std::unique_ptr<SearchWorkspace> MeshSearch::make_workspace() const {
  auto ws = std::make_unique<MeshWorkspace>();
  ws->components.prepare(bridges_);
  ws->search.prepare(search_mesh_.mesh, nav_.vertices.size(), every_end_numbered_);
  return ws;
}

std::vector<int> MeshSearch::mesh_cells_at(const Vec2& p) const {
  std::vector<int> cells;
  for (int c : grid_.candidates(p)) {
    if (nav_.contains(c, p, tol_)) cells.push_back(c);
  }
  return cells;
}

std::vector<int> MeshSearch::search_cells_at(const Vec2& p) const {
  std::vector<int> cells;
  for (int c : mesh_cells_at(p)) {
    const int m = search_mesh_.cell_of[static_cast<std::size_t>(c)];
    if (std::find(cells.begin(), cells.end(), m) == cells.end()) cells.push_back(m);
  }
  return cells;
}

SearchPath MeshSearch::shortest_path(const QueryEnds& ends, SearchWorkspace& workspace, QueryStats& stats) const {
  auto& ws = static_cast<MeshWorkspace&>(workspace);
  SearchInput in;
  in.mesh = &search_mesh_.mesh;
  in.vertex_count = nav_.vertices.size();
  in.every_end_numbered = every_end_numbered_;
  in.start = ends.start;
  in.goal = ends.goal;
  in.tol = tol_;
  in.start_cells = search_cells_at(ends.start);
  in.goal_cells = search_cells_at(ends.goal);
  if (in.start_cells.empty() || in.goal_cells.empty()) {
    throw std::logic_error("global: a covered point lies in no cell of the navigation mesh");
  }
  for (int c : in.start_cells) {
    if (std::find(in.goal_cells.begin(), in.goal_cells.end(), c) != in.goal_cells.end()) {
      SearchPath straight;  // one convex cell holds both
      straight.found = true;
      straight.length = (ends.goal - ends.start).norm();
      straight.bends = {ends.start, ends.goal};
      return straight;
    }
  }
  in.component = bridges_.component.data();
  const PathComponents::Marks marks = ws.components.mark(bridges_, in.start_cells, in.goal_cells);
  in.allowed = marks.allowed;
  in.allowed_stamp = marks.stamp;
  SearchPath path = interval_search(in, ws.search, stats);
  if (!path.found) {
    // Start and goal share a component, so a path exists: losing it is a defect, not a status.
    throw std::logic_error("global: the interval search missed a path between connected cells");
  }
  return path;
}

std::size_t MeshSearch::memory_bytes() const {
  return nav_.memory_bytes() + search_mesh_.memory_bytes() + bridges_.memory_bytes() + grid_.memory_bytes();
}

}  // namespace cellfly::core::global::detail
