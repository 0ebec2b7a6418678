#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core::sequence_exact {

/// Which part of the solver produced the returned path.
enum class SequenceSolver {
  BendPointGraph,  ///< exact shortest path over the bend points (bend_point_graph.hpp)
  Barrier,         ///< log-barrier Newton method (barrier_solver.hpp)
};
std::string_view to_string(SequenceSolver solver);

struct SequenceExactOptions {
  double gap_tolerance = 1e-9;  ///< certified when length - lower_bound <= this * length
};

/// The optimum of P3(B) for one sequence, with a proof of optimality.
struct SequenceOptimum {
  std::vector<Vec2> points;  ///< u_0..u_N, one per lens (repeated points allowed)
  double length = 0.0;
  /// Dual bound of docs/math.md section 5 "Dual lower bound": no path for B is shorter.
  double lower_bound = 0.0;
  bool certified = false;  ///< length - lower_bound within the gap tolerance
  SequenceSolver solver = SequenceSolver::BendPointGraph;
  std::size_t graph_nodes = 0;
  int newton_steps = 0;  ///< 0 when the bend-point graph alone was certified
};

/// The exact optimum of P3(B). The optimal polyline bends only at points on two circles of the
/// sequence unless it touches some disk at a point of one circle only (possible when legs
/// have zero length: the path grazes a disk it must visit between two others that overlap).
/// So: the shortest path over the bend-point graph first, certified by the dual bound with
/// directions read off the path; when the bound does not close the gap (a touch, or a shared
/// corner whose directions the simple choice misses), the log-barrier method, and the better
/// of the two with the better bound. Throws std::invalid_argument when P3(B) is infeasible
/// (start outside the first disk, goal outside the last, or an empty lens).
SequenceOptimum solve_sequence_exactly(const SequenceProblem& problem, const SequenceExactOptions& options = {});

}  // namespace cellfly::core::sequence_exact
