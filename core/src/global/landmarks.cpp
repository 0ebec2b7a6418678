#include "landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

#include "cellfly/geometry/disjoint_sets.hpp"
#include "cellfly/geometry/huge_pages.hpp"
#include "radix_heap.hpp"

namespace cellfly::core::global {

namespace {

// A corner as the landmarks' Dijkstra reads it: what a pop needs, in one place.
struct Node {
  double bend;    // the shortest path so far that may bend at the corner reached
  float arrival;  // the direction of its last leg, from the x axis
  float base;     // CornerGraph::free_angle
  int begin;      // the corner's edges
  int end;
};

// What the landmarks' searches reuse from one to the next: fresh memory is slow to touch.
struct Work {
  detail::RadixHeap open;
  geometry::VisibilityScratch scratch;
  std::vector<int> seen;
  std::vector<Node> nodes;
  std::vector<double> d;

  explicit Work(const geometry::CornerGraph& graph) : nodes(graph.corner_count()), d(graph.corner_count()) {
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      nodes[v] = {Landmarks::kUnreached, 0.0F, graph.free_angle[v], graph.offsets[v], graph.offsets[v + 1]};
    }
  }
};

// Shortest-path distances in the coverage from corner `source` to every corner, into work.d.
void distances_from(const geometry::CoverageDecomposition& dec, const geometry::CornerGraph& graph, double tol,
                    int source, Work& work) {
  std::vector<Node>& nodes = work.nodes;
  std::vector<double>& d = work.d;
  for (Node& x : nodes) x.bend = Landmarks::kUnreached;
  std::fill(d.begin(), d.end(), Landmarks::kUnreached);
  detail::RadixHeap& open = work.open;
  open.restart();
  const geometry::Vec2& from = graph.corners[static_cast<std::size_t>(source)];
  d[static_cast<std::size_t>(source)] = 0.0;
  nodes[static_cast<std::size_t>(source)].bend = 0.0;
  open.push(0.0, source);
  work.seen.clear();
  geometry::visible_from_corner(dec, graph, source, tol, work.scratch, work.seen);
  for (int c : work.seen) {
    const geometry::Vec2 leg = graph.corners[static_cast<std::size_t>(c)] - from;
    const double len = leg.norm();
    d[static_cast<std::size_t>(c)] = std::min(d[static_cast<std::size_t>(c)], len);
    Node& y = nodes[static_cast<std::size_t>(c)];
    if (graph.taut(c, leg) && len < y.bend) {
      y.bend = len;
      y.arrival = static_cast<float>(std::atan2(leg.y(), leg.x()));
      open.push(len, c);
    }
  }
  // A shortest path bends at each corner round its wedge, and every shortest path into a corner
  // allows the turn the shortest paths through it take (one that did not could be cut short,
  // and they would not be shortest): so going on only by the taut turns of the path settled
  // loses no distance (the same argument as the corner search's).
  const std::span<const geometry::CornerEdge> edges(graph.edges);
  while (!open.empty()) {
    const auto [g, v] = open.pop();
    const Node x = nodes[static_cast<std::size_t>(v)];
    if (g > x.bend) continue;
    const auto all = edges.subspan(static_cast<std::size_t>(x.begin), static_cast<std::size_t>(x.end - x.begin));
    const auto onward = v == source ? all : geometry::CornerGraph::onward_run(all, x.base, x.arrival);
    for (const geometry::CornerEdge& e : onward) {
      const double ng = g + e.length;
      Node& y = nodes[static_cast<std::size_t>(e.to)];
      if (ng < y.bend) {
        y.bend = ng;
        y.arrival = geometry::CornerGraph::direction_angle(x.base, e);
        open.push(ng, e.to);
        // Its onward run (a prefix or a suffix of its edges) is read when it is settled: ask
        // for both ends now (the Dijkstra is bound by the cache misses of these reads).
        __builtin_prefetch(edges.data() + y.begin);
        __builtin_prefetch(edges.data() + std::max(y.end - 1, y.begin));
      }
    }
  }
  for (std::size_t v = 0; v < graph.corner_count(); ++v) {
    const double bend = nodes[v].bend;
    if (bend == Landmarks::kUnreached) continue;
    d[v] = std::min(d[v], bend);
    for (const geometry::CornerEdge& e : graph.end_edges_of(static_cast<int>(v))) {
      d[static_cast<std::size_t>(e.to)] = std::min(d[static_cast<std::size_t>(e.to)], bend + e.length);
    }
  }
}

// The corner farthest from the set measured in `nearest` (reached corners only), or -1.
int farthest(const std::vector<double>& nearest) {
  int best = -1;
  for (std::size_t v = 0; v < nearest.size(); ++v) {
    if (nearest[v] == Landmarks::kUnreached) continue;
    if (best < 0 || nearest[v] > nearest[static_cast<std::size_t>(best)]) best = static_cast<int>(v);
  }
  return best;
}

}  // namespace

std::size_t automatic_landmark_count(const geometry::CornerGraph& graph, double budget) {
  constexpr double kScansPerSweepStep = 4.2;
  constexpr double kFewest = 4.0;
  constexpr double kMost = 20.0;
  const double edges = std::max(1.0, static_cast<double>(graph.edges.size()));
  const double left = budget - kScansPerSweepStep * static_cast<double>(graph.sweep_steps);
  return static_cast<std::size_t>(std::clamp(std::floor(left / edges), kFewest, kMost));
}

Landmarks choose_landmarks(const geometry::CoverageDecomposition& dec, const geometry::CornerGraph& graph, double tol,
                           std::size_t count) {
  Landmarks lm;
  const std::size_t n = graph.corner_count();
  if (n == 0 || count == 0) return lm;
  // Start in the largest connected part of the graph.
  geometry::DisjointSets parts(n);
  for (std::size_t v = 0; v < n; ++v) {
    for (const geometry::CornerEdge& e : graph.edges_of(static_cast<int>(v))) {
      if (e.to > static_cast<int>(v)) parts.join_into(static_cast<int>(v), e.to);  // each segment once
    }
  }
  int parts_count = 0;
  const std::vector<int> part = parts.labels(parts_count);
  std::vector<int> size(static_cast<std::size_t>(parts_count), 0);
  for (int p : part) ++size[static_cast<std::size_t>(p)];
  const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  // The first landmark: the corner of that part farthest in a straight line from one of its corners.
  const auto any = static_cast<std::size_t>(std::find(part.begin(), part.end(), largest) - part.begin());
  int next = static_cast<int>(any);
  double farthest_so_far = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    const double d2 = (graph.corners[v] - graph.corners[any]).squaredNorm();
    if (part[v] == largest && d2 > farthest_so_far) {
      farthest_so_far = d2;
      next = static_cast<int>(v);
    }
  }
  Work work(graph);
  std::vector<double> nearest(n, Landmarks::kUnreached);
  // Row-major (a corner's distances together), filled a column per landmark.
  geometry::reserve_in_huge_pages(lm.distances, n * count);
  lm.distances.assign(n * count, Landmarks::kUnreached);
  while (lm.corners.size() < count && next >= 0 &&
         std::find(lm.corners.begin(), lm.corners.end(), next) == lm.corners.end()) {
    distances_from(dec, graph, tol, next, work);
    const std::size_t k = lm.corners.size();
    lm.corners.push_back(next);
    for (std::size_t v = 0; v < n; ++v) {
      lm.distances[v * count + k] = work.d[v];
      nearest[v] = std::min(nearest[v], work.d[v]);
    }
    next = farthest(nearest);
    if (next >= 0 && nearest[static_cast<std::size_t>(next)] == 0.0) break;  // every reached corner is a landmark
  }
  const std::size_t k = lm.corners.size();
  if (k < count) {  // stopped early: close up the rows
    for (std::size_t v = 0; v < n; ++v) {
      for (std::size_t j = 0; j < k; ++j) lm.distances[v * k + j] = lm.distances[v * count + j];
    }
    lm.distances.resize(n * k);
  }
  return lm;
}

}  // namespace cellfly::core::global
