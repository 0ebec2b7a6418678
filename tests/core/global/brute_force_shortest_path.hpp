#pragma once

// An independent, deliberately naive shortest path in a union of disks for the tests of the
// global method: the visibility graph of {start, goal} and every circle-circle crossing not
// strictly inside a third disk, an edge when the segment lies in the union (the disks'
// parameter intervals cover [0, 1]), Dijkstra. O(V^2 L) per query.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

#include "cellfly/geometry/circle_intersection.hpp"
#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::testing {

struct BruteForcePath {
  bool covered_start = false;
  bool covered_goal = false;
  bool found = false;
  double length = 0.0;
  std::vector<geometry::Vec2> bends;  // start, corners, goal
};

inline bool segment_in_union(const geometry::Vec2& p, const geometry::Vec2& q,
                             const std::vector<geometry::Disk>& disks) {
  std::vector<geometry::Interval> pieces;
  for (const geometry::Disk& d : disks) {
    if (auto in = geometry::segment_disk_interval(p, q, d)) pieces.push_back(*in);
  }
  std::sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) { return a.lo < b.lo; });
  const double len = std::max((q - p).norm(), 1e-300);
  const double gap = 1e-9 / len;  // parameter slack: tangent disks touch at one point
  double reached = 0.0;
  for (const geometry::Interval& iv : pieces) {
    if (iv.lo > reached + gap) return false;
    reached = std::max(reached, iv.hi);
  }
  return reached >= 1.0 - gap;
}

inline BruteForcePath brute_force_shortest_path(const std::vector<geometry::Disk>& disks, const geometry::Vec2& start,
                                                const geometry::Vec2& goal) {
  using geometry::Vec2;
  BruteForcePath out;
  for (const geometry::Disk& d : disks) {
    out.covered_start = out.covered_start || d.contains(start);
    out.covered_goal = out.covered_goal || d.contains(goal);
  }
  if (!out.covered_start || !out.covered_goal) return out;
  std::vector<Vec2> v{start, goal};
  for (std::size_t i = 0; i < disks.size(); ++i) {
    for (std::size_t j = i + 1; j < disks.size(); ++j) {
      const geometry::CircleIntersection cs = geometry::intersect_circles(disks[i], disks[j]);
      if (cs.relation == geometry::CircleRelation::Coincident) continue;
      for (int k = 0; k < cs.count; ++k) {
        const Vec2& c = cs.points[static_cast<std::size_t>(k)];
        bool inside = false;
        for (std::size_t m = 0; m < disks.size() && !inside; ++m) {
          if (m == i || m == j) continue;
          inside = (c - disks[m].center).norm() < disks[m].radius * (1.0 - 1e-12);
        }
        if (!inside) v.push_back(c);
      }
    }
  }
  const std::size_t n = v.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  std::vector<char> done(n, 0);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[0] = 0.0;
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [d, a] = open.top();
    open.pop();
    if (done[a]) continue;
    done[a] = 1;
    if (a == 1) break;
    for (std::size_t b = 0; b < n; ++b) {
      if (done[b]) continue;
      const double w = (v[b] - v[a]).norm();
      if (d + w >= dist[b]) continue;
      if (!segment_in_union(v[a], v[b], disks)) continue;
      dist[b] = d + w;
      prev[b] = static_cast<int>(a);
      open.push({dist[b], b});
    }
  }
  if (!done[1]) return out;
  out.found = true;
  out.length = dist[1];
  for (int k = 1; k >= 0; k = prev[static_cast<std::size_t>(k)]) out.bends.push_back(v[static_cast<std::size_t>(k)]);
  std::reverse(out.bends.begin(), out.bends.end());
  return out;
}

}  // namespace cellfly::testing
