// A* over the corner graph (docs/global.md, "The corner graph").
#include "corner_search.hpp"

#include "radix_heap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>

namespace cellfly::core::global::detail {

namespace {

// Per-thread storage reused by successive searches, valid where the stamp is the search's.
struct CornerWorkspace {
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

  void begin(std::size_t corners) {
    if (labels.size() < corners) {
      labels.assign(corners, Label{0.0, 0.0, -1, 0, 0.0F});
      to_goal.assign(corners, 0.0);
      goal_stamp.assign(corners, 0);
      stamp = 0;
    }
    if (++stamp == 0) {
      for (Label& l : labels) l.stamp = 0;
      std::fill(goal_stamp.begin(), goal_stamp.end(), 0U);
      stamp = 1;
    }
  }
};

CornerWorkspace& workspace() {
  thread_local CornerWorkspace ws;
  return ws;
}

}  // namespace

void prepare_corner_search(std::size_t corners) { workspace().begin(corners); }

SearchPath corner_search(const CornerSearchInput& in, QueryStats& stats) {
  CornerWorkspace& ws = workspace();
  const geometry::CornerGraph& graph = *in.graph;
  ws.begin(graph.corner_count());
  for (const auto& [c, d] : in.goal_corners) {
    ws.to_goal[static_cast<std::size_t>(c)] = d;
    ws.goal_stamp[static_cast<std::size_t>(c)] = ws.stamp;
  }
  // The landmarks' distances to the goal: through the last corner before it, which it sees.
  const bool use_landmarks = in.landmarks != nullptr && in.landmarks->count() > 0;
  std::vector<double> goal_landmarks;
  if (use_landmarks) {
    goal_landmarks.assign(in.landmarks->count(), Landmarks::kUnreached);
    for (const auto& [c, d] : in.goal_seen) {
      const double* row = in.landmarks->row(c);
      for (std::size_t k = 0; k < goal_landmarks.size(); ++k) {
        if (row[k] != Landmarks::kUnreached) goal_landmarks[k] = std::min(goal_landmarks[k], row[k] + d);
      }
    }
  }
  const CornerRecord* records = in.records;
  auto bound = [&](int v) {
    const double straight = (records[v].position - in.goal).norm();
    return use_landmarks ? std::max(straight, in.landmarks->bound(v, goal_landmarks.data())) : straight;
  };
  RadixHeap open;  // keys g + bound (consistent: they never fall along a path)
  // A shortest path crosses no bridge twice, so it never enters a component off the bridge
  // forest's path between the start's and the goal's; and where it bends at a corner it passes
  // from one of the corner's two cells to the other (the uncovered wedge it wraps holds the
  // radical axis beyond the corner), so both their components are on that path.
  auto on_path = [&](int v) {
    if (in.allowed == nullptr) return true;
    const std::array<int, 2>& comps = records[v].components;
    return comps[0] < 0 || (in.allowed[static_cast<std::size_t>(comps[0])] == in.allowed_stamp &&
                            in.allowed[static_cast<std::size_t>(comps[1])] == in.allowed_stamp);
  };
  auto reach = [&](int v, double g, int parent, float arrival) {
    if (!on_path(v)) {
      ++stats.nodes_off_path;
      return;
    }
    CornerWorkspace::Label& l = ws.labels[static_cast<std::size_t>(v)];
    double h = 0.0;
    if (l.stamp == ws.stamp) {
      if (l.g <= g) return;
      h = l.h;  // a corner's bound does not change within a search
    } else {
      h = bound(v);
    }
    l = {g, h, parent, ws.stamp, arrival};
    open.push(g + h, v);
    // Its onward run is a prefix or a suffix of its edges, read when it is expanded: ask for
    // both ends now (the search is bound by such cache misses).
    __builtin_prefetch(graph.edges.data() + records[v].edges_begin);
    __builtin_prefetch(graph.edges.data() + std::max(records[v + 1].edges_begin - 1, records[v].edges_begin));
    ++stats.nodes_generated;
  };
  for (const auto& [c, d] : in.start_corners) {
    const Vec2 leg = graph.corners[static_cast<std::size_t>(c)] - in.start;
    reach(c, d, -1, static_cast<float>(std::atan2(leg.y(), leg.x())));
  }
  double best = std::numeric_limits<double>::infinity();
  int last = -1;
  while (!open.empty()) {
    const auto [key, v] = open.pop();
    if (key >= best) break;
    const CornerWorkspace::Label l = ws.labels[static_cast<std::size_t>(v)];
    // Reached more cheaply since (the heap may have raised a key by a rounding error, so a key
    // within that of the label's is the label's own).
    const double label_key = l.g + l.h;
    if (key > label_key + 1e-12 * (1.0 + label_key)) continue;
    ++stats.nodes_expanded;
    if (ws.goal_stamp[static_cast<std::size_t>(v)] == ws.stamp) {
      const double through = l.g + ws.to_goal[static_cast<std::size_t>(v)];
      if (through < best) {
        best = through;
        last = v;
      }
    }
    // Only the taut turns (the label is v's shortest path so far: a shortest path that went on
    // from v otherwise could be cut short, so it would not go through v).
    const CornerRecord& r = records[v];
    const auto all = std::span<const geometry::CornerEdge>(graph.edges)
                         .subspan(static_cast<std::size_t>(r.edges_begin),
                                  static_cast<std::size_t>(records[v + 1].edges_begin - r.edges_begin));
    const auto run = geometry::CornerGraph::onward_run(all, r.free_angle, l.arrival);
    // What reaching each successor reads (its record, label and landmark row), asked for all
    // at once so that the misses overlap.
    for (const geometry::CornerEdge& e : run) {
      __builtin_prefetch(records + e.to);
      __builtin_prefetch(ws.labels.data() + e.to);
      if (use_landmarks) __builtin_prefetch(in.landmarks->row(e.to));
    }
    for (const geometry::CornerEdge& e : run) {
      reach(e.to, l.g + e.length, v, geometry::CornerGraph::direction_angle(r.free_angle, e));
    }
  }
  SearchPath out;
  if (last < 0) return out;
  out.found = true;
  out.length = best;
  out.bends.push_back(in.goal);
  for (int v = last; v >= 0; v = ws.labels[static_cast<std::size_t>(v)].parent) {
    out.bends.push_back(graph.corners[static_cast<std::size_t>(v)]);
  }
  out.bends.push_back(in.start);
  std::reverse(out.bends.begin(), out.bends.end());
  out.drop_repeated_bends(in.tol, in.goal);  // the start may be a corner
  return out;
}

}  // namespace cellfly::core::global::detail
