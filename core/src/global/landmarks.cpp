#include "cellfly/core/global/landmarks.hpp"

#include <algorithm>
#include <utility>

#include "cellfly/geometry/disjoint_sets.hpp"
#include "cellfly/geometry/huge_pages.hpp"
#include "radix_heap.hpp"

namespace cellfly::core::global {

namespace {

// Shortest-path distances in the coverage from corner `source` to every corner.
void distances_from(const geometry::CoverageDecomposition& dec, const geometry::CornerGraph& graph, double tol, int source,
                    geometry::VisibilityScratch& scratch, std::vector<double>& bend, std::vector<double>& d) {
  bend.assign(graph.corner_count(), Landmarks::kUnreached);  // paths that may bend at the corner reached
  if (d.capacity() < graph.corner_count()) geometry::reserve_in_huge_pages(d, graph.corner_count());
  d.assign(graph.corner_count(), Landmarks::kUnreached);
  detail::RadixHeap open;
  const geometry::Vec2& from = graph.corners[static_cast<std::size_t>(source)];
  d[static_cast<std::size_t>(source)] = 0.0;
  bend[static_cast<std::size_t>(source)] = 0.0;
  open.push(0.0, source);
  std::vector<int> seen;
  geometry::visible_from_corner(dec, graph, source, tol, scratch, seen);
  for (int c : seen) {
    const geometry::Vec2 leg = graph.corners[static_cast<std::size_t>(c)] - from;
    const double len = leg.norm();
    d[static_cast<std::size_t>(c)] = std::min(d[static_cast<std::size_t>(c)], len);
    if (graph.taut(c, leg) && len < bend[static_cast<std::size_t>(c)]) {
      bend[static_cast<std::size_t>(c)] = len;
      open.push(len, c);
    }
  }
  while (!open.empty()) {
    const auto [g, v] = open.pop();
    if (g > bend[static_cast<std::size_t>(v)]) continue;
    for (const geometry::CornerEdge& e : graph.edges_of(v)) {
      const double ng = g + e.length;
      if (ng < bend[static_cast<std::size_t>(e.to)]) {
        bend[static_cast<std::size_t>(e.to)] = ng;
        open.push(ng, e.to);
      }
    }
  }
  for (std::size_t v = 0; v < graph.corner_count(); ++v) {
    if (bend[v] == Landmarks::kUnreached) continue;
    d[v] = std::min(d[v], bend[v]);
    for (const geometry::CornerEdge& e : graph.end_edges_of(static_cast<int>(v))) {
      d[static_cast<std::size_t>(e.to)] = std::min(d[static_cast<std::size_t>(e.to)], bend[v] + e.length);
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

Landmarks choose_landmarks(const geometry::CoverageDecomposition& dec, const geometry::CornerGraph& graph, double tol,
                           std::size_t count) {
  Landmarks lm;
  const std::size_t n = graph.corner_count();
  if (n == 0 || count == 0) return lm;
  // Start in the largest connected part of the graph.
  geometry::DisjointSets parts(n);
  for (std::size_t v = 0; v < n; ++v) {
    for (const geometry::CornerEdge& e : graph.edges_of(static_cast<int>(v))) parts.join_into(static_cast<int>(v), e.to);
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
  geometry::VisibilityScratch scratch;
  std::vector<double> bend;
  std::vector<double> d;
  std::vector<double> nearest(n, Landmarks::kUnreached);
  std::vector<std::vector<double>> from;
  while (from.size() < count && next >= 0 &&
         std::find(lm.corners.begin(), lm.corners.end(), next) == lm.corners.end()) {
    distances_from(dec, graph, tol, next, scratch, bend, d);
    lm.corners.push_back(next);
    for (std::size_t v = 0; v < n; ++v) nearest[v] = std::min(nearest[v], d[v]);
    from.push_back(std::move(d));
    next = farthest(nearest);
    if (next >= 0 && nearest[static_cast<std::size_t>(next)] == 0.0) break;  // every reached corner is a landmark
  }
  const std::size_t k = lm.corners.size();
  geometry::reserve_in_huge_pages(lm.distances, n * k);
  lm.distances.resize(n * k);
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t j = 0; j < k; ++j) lm.distances[v * k + j] = from[j][v];
  }
  return lm;
}

}  // namespace cellfly::core::global
