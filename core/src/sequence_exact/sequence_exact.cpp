#include "cellfly/core/sequence_exact/sequence_exact.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "cellfly/core/sequence_exact/barrier_solver.hpp"
#include "cellfly/core/sequence_exact/bend_point_graph.hpp"
#include "cellfly/core/sequence_exact/dual_bound.hpp"

namespace cellfly::core::sequence_exact {

std::string_view to_string(SequenceSolver solver) {
  return solver == SequenceSolver::Barrier ? "barrier" : "bend-point-graph";
}

namespace {

void check_feasible(const SequenceProblem& p) {
  if (p.disks.empty()) throw std::invalid_argument("solve_sequence_exactly: empty sequence");
  if (!p.disks.front().contains(p.start))
    throw std::invalid_argument("solve_sequence_exactly: the start is outside the first disk");
  if (!p.disks.back().contains(p.goal))
    throw std::invalid_argument("solve_sequence_exactly: the goal is outside the last disk");
  for (std::size_t k = 1; k < p.disks.size(); ++k) {
    if (!geometry::disks_overlap(p.disks[k - 1], p.disks[k])) {
      throw std::invalid_argument("solve_sequence_exactly: disks " + std::to_string(k - 1) + " and " +
                                  std::to_string(k) + " of the sequence do not overlap");
    }
  }
}

// The problem moved so that the start is the origin: the bound's terms y . u then carry
// no large coordinates.
SequenceProblem centred(const SequenceProblem& p) {
  SequenceProblem q = p;
  q.start = Vec2(0.0, 0.0);
  q.goal = p.goal - p.start;
  for (Disk& d : q.disks) d.center -= p.start;
  return q;
}

}  // namespace

SequenceOptimum solve_sequence_exactly(const SequenceProblem& problem, const SequenceExactOptions& options) {
  check_feasible(problem);
  const SequenceProblem p = centred(problem);
  SequenceOptimum out;
  auto close_enough = [&](double length, double bound) {
    return length - bound <= options.gap_tolerance * length + 1e-15 * p.disks.front().radius;
  };

  const BendPointPath graph = shortest_bend_point_path(p);
  out.graph_nodes = graph.nodes;
  double bound = -std::numeric_limits<double>::infinity();
  // The reported bound: the same directions y, evaluated on the problem as given (the centred
  // copy's coordinates are rounded differences, so its bound is not one of the original).
  double proved = -std::numeric_limits<double>::infinity();
  if (graph.found) {
    const std::vector<Vec2> y = leg_directions(p, graph.points);
    bound = dual_lower_bound(p, y);
    proved = dual_lower_bound(problem, y);
    out.points = graph.points;
    out.length = graph.length;
    out.solver = SequenceSolver::BendPointGraph;
  }
  if (!graph.found || !close_enough(graph.length, bound)) {
    const BarrierResult barrier = solve_by_barrier(p);
    out.newton_steps = barrier.newton_steps;
    bound = std::max(bound, barrier.lower_bound);
    if (!barrier.dual.empty()) proved = std::max(proved, dual_lower_bound(problem, barrier.dual));
    if (!graph.found || barrier.length < graph.length) {
      out.points = barrier.points;
      out.length = barrier.length;
      out.solver = SequenceSolver::Barrier;
    }
  }
  out.lower_bound = std::min(proved, out.length);
  out.certified = close_enough(out.length, bound);
  for (Vec2& u : out.points) u += problem.start;
  out.points.front() = problem.start;
  out.points.back() = problem.goal;
  return out;
}

}  // namespace cellfly::core::sequence_exact
