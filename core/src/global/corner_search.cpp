// A* over the corner graph (docs/global.md, "The corner graph").
#include "corner_search.hpp"

#include "radix_heap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

namespace cellfly::core::global::detail {

void CornerSearchWorkspace::begin(std::size_t corners) {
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

namespace {

// The goal's corners and how far each is from the goal, into the workspace.
void mark_goal_corners(const CornerSearchInput& in, CornerSearchWorkspace& ws) {
  for (const auto& [c, d] : in.goal_corners) {
    ws.to_goal[static_cast<std::size_t>(c)] = d;
    ws.goal_stamp[static_cast<std::size_t>(c)] = ws.stamp;
  }
}

// The landmarks' distances to the goal: through the last corner before it, which it sees.
std::vector<double> landmark_distances_to_goal(const CornerSearchInput& in) {
  std::vector<double> to_goal(in.landmarks->count(), Landmarks::kUnreached);
  for (const auto& [c, d] : in.goal_seen) {
    const double* row = in.landmarks->row(c);
    for (std::size_t k = 0; k < to_goal.size(); ++k) {
      if (row[k] != Landmarks::kUnreached) to_goal[k] = std::min(to_goal[k], row[k] + d);
    }
  }
  return to_goal;
}

// The search proper: labels in the workspace, keys g + bound on a radix heap (consistent:
// they never fall along a path).
class CornerAStar {
 public:
  CornerAStar(const CornerSearchInput& in, CornerSearchWorkspace& ws, QueryStats& stats)
      : in_(in),
        graph_(*in.graph),
        records_(in.records),
        ws_(ws),
        stats_(stats),
        use_landmarks_(in.landmarks != nullptr && in.landmarks->count() > 0) {
    if (use_landmarks_) goal_landmarks_ = landmark_distances_to_goal(in);
  }

  // Reaches the start's corners, then settles corners until no key can beat the best path to
  // the goal; returns the last corner of that path (-1: none found).
  int run() {
    for (const auto& [c, d] : in_.start_corners) {
      const Vec2 leg = graph_.corners[static_cast<std::size_t>(c)] - in_.start;
      reach(c, d, -1, static_cast<float>(std::atan2(leg.y(), leg.x())));
    }
    while (!open_.empty()) {
      const auto [key, v] = open_.pop();
      if (key >= best_) break;
      expand(key, v);
    }
    return last_;
  }

  [[nodiscard]] double best() const { return best_; }

 private:
  const CornerSearchInput& in_;
  const geometry::CornerGraph& graph_;
  const CornerRecord* records_;
  CornerSearchWorkspace& ws_;
  QueryStats& stats_;
  bool use_landmarks_;
  std::vector<double> goal_landmarks_;
  RadixHeap open_;
  double best_ = std::numeric_limits<double>::infinity();  // the shortest path to the goal so far
  int last_ = -1;                                          // its last corner

  [[nodiscard]] double bound(int v) const {
    const double straight = (records_[v].position - in_.goal).norm();
    return use_landmarks_ ? std::max(straight, in_.landmarks->bound(v, goal_landmarks_.data())) : straight;
  }

  // A shortest path crosses no bridge twice, so it never enters a component off the bridge
  // forest's path between the start's and the goal's; and where it bends at a corner it passes
  // from one of the corner's two cells to the other (the uncovered wedge it wraps holds the
  // radical axis beyond the corner), so both their components are on that path.
  [[nodiscard]] bool on_path(int v) const {
    if (in_.allowed == nullptr) return true;
    const std::array<int, 2>& comps = records_[v].components;
    return comps[0] < 0 || (in_.allowed[static_cast<std::size_t>(comps[0])] == in_.allowed_stamp &&
                            in_.allowed[static_cast<std::size_t>(comps[1])] == in_.allowed_stamp);
  }

  void reach(int v, double g, int parent, float arrival) {
    if (!on_path(v)) {
      ++stats_.nodes_off_path;
      return;
    }
    CornerSearchWorkspace::Label& l = ws_.labels[static_cast<std::size_t>(v)];
    double h = 0.0;
    if (l.stamp == ws_.stamp) {
      if (l.g <= g) return;
      h = l.h;  // a corner's bound does not change within a search
    } else {
      h = bound(v);
    }
    l = {g, h, parent, ws_.stamp, arrival};
    open_.push(g + h, v);
    // Its onward run is a prefix or a suffix of its edges, read when it is expanded: ask for
    // both ends now (the search is bound by such cache misses).
    __builtin_prefetch(graph_.edges.data() + records_[v].edges_begin);
    __builtin_prefetch(graph_.edges.data() + std::max(records_[v + 1].edges_begin - 1, records_[v].edges_begin));
    ++stats_.nodes_generated;
  }

  void expand(double key, int v) {
    const CornerSearchWorkspace::Label l = ws_.labels[static_cast<std::size_t>(v)];
    // Reached more cheaply since (the heap may have raised a key by a rounding error, so a key
    // within that of the label's is the label's own).
    const double label_key = l.g + l.h;
    if (key > label_key + 1e-12 * (1.0 + label_key)) return;
    ++stats_.nodes_expanded;
    if (ws_.goal_stamp[static_cast<std::size_t>(v)] == ws_.stamp) {
      const double through = l.g + ws_.to_goal[static_cast<std::size_t>(v)];
      if (through < best_) {
        best_ = through;
        last_ = v;
      }
    }
    // Only the taut turns (the label is v's shortest path so far: a shortest path that went on
    // from v otherwise could be cut short, so it would not go through v).
    const CornerRecord& r = records_[v];
    const auto all = std::span<const geometry::CornerEdge>(graph_.edges)
                         .subspan(static_cast<std::size_t>(r.edges_begin),
                                  static_cast<std::size_t>(records_[v + 1].edges_begin - r.edges_begin));
    const auto run = geometry::CornerGraph::onward_run(all, r.free_angle, l.arrival);
    // What reaching each successor reads (its record, label and landmark row), asked for all
    // at once so that the misses overlap.
    for (const geometry::CornerEdge& e : run) {
      __builtin_prefetch(records_ + e.to);
      __builtin_prefetch(ws_.labels.data() + e.to);
      if (use_landmarks_) __builtin_prefetch(in_.landmarks->row(e.to));
    }
    for (const geometry::CornerEdge& e : run) {
      reach(e.to, l.g + e.length, v, geometry::CornerGraph::direction_angle(r.free_angle, e));
    }
  }
};

// The path start -> ... -> last -> goal of length `length`, by the labels' parents.
SearchPath trace_path(const CornerSearchInput& in, const CornerSearchWorkspace& ws, int last, double length) {
  SearchPath out;
  out.found = true;
  out.length = length;
  out.bends.push_back(in.goal);
  for (int v = last; v >= 0; v = ws.labels[static_cast<std::size_t>(v)].parent) {
    out.bends.push_back(in.graph->corners[static_cast<std::size_t>(v)]);
  }
  out.bends.push_back(in.start);
  std::reverse(out.bends.begin(), out.bends.end());
  out.drop_repeated_bends(in.tol, in.goal);  // the start may be a corner
  return out;
}

}  // namespace

SearchPath corner_search(const CornerSearchInput& in, CornerSearchWorkspace& ws, QueryStats& stats) {
  ws.begin(in.graph->corner_count());
  mark_goal_corners(in, ws);
  CornerAStar search(in, ws, stats);
  const int last = search.run();
  if (last < 0) return {};
  return trace_path(in, ws, last, search.best());
}

}  // namespace cellfly::core::global::detail
