#include "corner_graph_search.hpp"

#include <array>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "corner_search.hpp"
#include "path_components.hpp"

namespace cellfly::core::global::detail {

namespace {

struct CornerGraphWorkspace final : SearchWorkspace {
  PathComponents components;
  geometry::VisibilityScratch visibility;
  std::vector<int> seen;
  CornerSearchWorkspace search;
};

// Per corner, the bridge-forest components of its two cells ({-1, -1} where more cells meet).
std::vector<std::array<int, 2>> corner_components(const geometry::CoverageDecomposition& dec,
                                                  const geometry::CornerGraph& graph,
                                                  const geometry::BridgeTree& bridges) {
  std::vector<std::array<int, 2>> components(graph.corner_count());
  for (std::size_t c = 0; c < components.size(); ++c) {
    const geometry::Portal& own = dec.portals[static_cast<std::size_t>(graph.portal_of[c])];
    components[c] = graph.more_cells[c] != 0
                        ? std::array<int, 2>{-1, -1}
                        : std::array<int, 2>{bridges.component[static_cast<std::size_t>(own.cell_a)],
                                             bridges.component[static_cast<std::size_t>(own.cell_b)]};
  }
  return components;
}

}  // namespace

std::unique_ptr<CornerGraphSearch> CornerGraphSearch::build(const geometry::CoverageDecomposition& dec, double tol,
                                                            const GlobalOptions& options) {
  geometry::CornerGraphOptions graph_options;
  graph_options.max_steps_per_corner = options.search == GlobalOptions::Search::Corners
                                           ? std::numeric_limits<double>::infinity()
                                           : options.max_sweep_steps_per_corner;
  std::optional<geometry::CornerGraph> graph = geometry::build_corner_graph(dec, tol, graph_options);
  if (!graph) return nullptr;
  return std::unique_ptr<CornerGraphSearch>(new CornerGraphSearch(dec, tol, std::move(*graph), options));
}

CornerGraphSearch::CornerGraphSearch(const geometry::CoverageDecomposition& dec, double tol,
                                     geometry::CornerGraph graph, const GlobalOptions& options)
    : tol_(tol), graph_(std::move(graph)) {
  if (graph_.corner_count() >= options.landmarks_from_corners) {
    const std::size_t count =
        options.landmarks ? *options.landmarks : automatic_landmark_count(graph_, options.landmark_budget);
    landmarks_ = choose_landmarks(dec, graph_, tol_, count);
  }
  bridges_ = geometry::bridge_tree(dec);
  records_ = corner_records(graph_, corner_components(dec, graph_, bridges_));
}

std::unique_ptr<SearchWorkspace> CornerGraphSearch::make_workspace() const {
  auto ws = std::make_unique<CornerGraphWorkspace>();
  ws->components.prepare(bridges_);
  ws->visibility.prepare(graph_.corner_count());
  ws->search.begin(graph_.corner_count());
  return ws;
}

SearchPath CornerGraphSearch::shortest_path(const QueryEnds& ends, SearchWorkspace& workspace,
                                            QueryStats& stats) const {
  auto& ws = static_cast<CornerGraphWorkspace&>(workspace);
  CornerSearchInput in;
  in.graph = &graph_;
  in.landmarks = &landmarks_;
  in.start = ends.start;
  in.goal = ends.goal;
  in.tol = tol_;
  // The corners each end sees, where a path from it may bend.
  auto taut_seen = [&](const Vec2& p, const std::vector<int>& cells, std::vector<std::pair<int, double>>& out,
                       std::vector<std::pair<int, double>>* all) {
    ws.seen.clear();
    geometry::visible_corners(graph_, p, cells, tol_, ws.visibility, ws.seen);
    for (int c : ws.seen) {
      const Vec2 d = graph_.corners[static_cast<std::size_t>(c)] - p;
      if (all != nullptr) all->emplace_back(c, d.norm());
      if (graph_.taut(c, d)) out.emplace_back(c, d.norm());
    }
  };
  in.records = records_.data();
  const PathComponents::Marks marks = ws.components.mark(bridges_, ends.start_cells, ends.goal_cells);
  in.allowed = marks.allowed;
  in.allowed_stamp = marks.stamp;
  taut_seen(ends.start, ends.start_cells, in.start_corners, nullptr);
  taut_seen(ends.goal, ends.goal_cells, in.goal_corners, &in.goal_seen);
  SearchPath path = corner_search(in, ws.search, stats);
  if (!path.found) {
    // Start and goal share a component, so a path exists: losing it is a defect, not a status.
    throw std::logic_error("global: the corner search missed a path between connected cells");
  }
  return path;
}

std::size_t CornerGraphSearch::memory_bytes() const {
  return graph_.memory_bytes() + landmarks_.memory_bytes() + records_.capacity() * sizeof(CornerRecord) +
         bridges_.memory_bytes();
}

}  // namespace cellfly::core::global::detail
