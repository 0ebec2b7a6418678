#pragma once

#include <cstddef>
#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core::sequence_exact {

struct BendPointPath {
  bool found = false;
  std::vector<Vec2> points;  ///< u_0..u_N
  double length = 0.0;
  std::size_t nodes = 0;  ///< graph size, for statistics
};

/// The shortest path for P3(B) among those that bend only at the start, the goal and the
/// intersection points of two circles of the sequence (Proposition 1 and convexity: where
/// every handover point at a bend is a corner, this is the optimum).
/// Nodes are (point, lens n) with the point in lens n, in order of n; an edge (p, n) -> (q, m),
/// m > n, when the segment pq meets lenses n+1..m-1 in order (non-decreasing parameters).
/// The shortest path over this acyclic graph places u_n at the nodes and, greedily, on the
/// segments between them. `found` is false when no such path exists (the optimum then
/// touches some disk at a point of one circle only).
BendPointPath shortest_bend_point_path(const SequenceProblem& problem);

}  // namespace cellfly::core::sequence_exact
