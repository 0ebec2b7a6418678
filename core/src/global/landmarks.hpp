#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "cellfly/geometry/corner_graph.hpp"

namespace cellfly::core::global {

/// Landmark (ALT) lower bounds for searches over the corner graph (Goldberg and Harrelson,
/// 2005): the exact shortest-path distances in the coverage from a few landmark corners to every
/// corner. They are a metric, so |D(l, t) - D(l, v)| <= D(v, t) for every landmark l, which
/// bounds the distance left from corner v to the goal t far better than the straight line
/// where the coverage winds. (Distances in the graph itself would not do: its paths must bend
/// tautly at both ends, and the bound with the goal as an end needs the triangle inequality
/// through the goal, which is not a corner.)
struct Landmarks {
  static constexpr double kUnreached = std::numeric_limits<double>::infinity();
  std::vector<int> corners;       ///< the landmarks
  std::vector<double> distances;  ///< [v * count() + k]: D(landmark k, corner v), kUnreached across components

  [[nodiscard]] std::size_t count() const { return corners.size(); }
  [[nodiscard]] const double* row(int v) const { return distances.data() + static_cast<std::size_t>(v) * count(); }
  /// The bound at corner v, given to_goal[k] = D(landmark k, goal) (kUnreached when unknown).
  [[nodiscard]] double bound(int v, const double* to_goal) const {
    const double* r = row(v);
    double best = 0.0;
    for (std::size_t k = 0; k < count(); ++k) {
      if (r[k] != kUnreached && to_goal[k] != kUnreached) best = std::max(best, std::abs(to_goal[k] - r[k]));
    }
    return best;
  }
  [[nodiscard]] std::size_t memory_bytes() const {
    return corners.capacity() * sizeof(int) + distances.capacity() * sizeof(double);
  }
};

/// How many landmarks a graph gets by default: as many as fit in what its build's sweeps leave
/// of a preprocessing budget, counted in edge scans (a landmark's Dijkstra scans every edge
/// once; a sweep step costs about 4.2 scans, measured), between 4 and 20. Where the sweeps were
/// cheap the searches wind through sparse coverage and gain most from more landmarks.
std::size_t automatic_landmark_count(const geometry::CornerGraph& graph, double budget);

/// `count` landmarks chosen far apart (each the corner farthest from those before; the first, in
/// the graph's largest connected part, the farthest in a straight line from another corner of
/// it), with one visibility sweep and one Dijkstra over the graph each: the sweep gives the first
/// legs (which need not be taut at the landmark), the graph the bends, and its end edges the last
/// legs (which need not be taut at the corner reached).
Landmarks choose_landmarks(const geometry::CoverageDecomposition& dec, const geometry::CornerGraph& graph, double tol,
                           std::size_t count);

}  // namespace cellfly::core::global
