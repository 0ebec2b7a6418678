#include "cellfly/core/paper/outage_alternating_iteration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cellfly/core/outage/outage_solver.hpp"
#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core::paper {

namespace {

// u_k = v_k in the middle of the lens's chord on the line of centres, or the nearest points of
// two disjoint disks (the shortest possible outage leg).
std::vector<Vec2> centre_line_start(const outage::OutageSequenceProblem& problem) {
  const std::size_t n = problem.disks.size();
  std::vector<Vec2> x(2 * n, problem.start);
  x.back() = problem.goal;
  for (std::size_t k = 1; k < n; ++k) {
    const Disk& a = problem.disks[k - 1];
    const Disk& b = problem.disks[k];
    const Vec2 between = b.center - a.center;
    const double dist = between.norm();
    const Vec2 e = dist > 0.0 ? Vec2(between / dist) : Vec2(1.0, 0.0);
    if (dist <= a.radius + b.radius) {
      const double lo = std::max(-a.radius, dist - b.radius);
      const double hi = std::min(a.radius, dist + b.radius);
      x[2 * k - 1] = x[2 * k] = a.center + 0.5 * (lo + hi) * e;
    } else {
      x[2 * k - 1] = a.center + a.radius * e;
      x[2 * k] = b.center - b.radius * e;
    }
  }
  return x;
}

double outage_total(const std::vector<Vec2>& x) {
  double total = 0.0;
  for (std::size_t k = 1; 2 * k + 1 < x.size(); ++k) total += (x[2 * k] - x[2 * k - 1]).norm();
  return total;
}

// The pair k's two-point subproblem given its neighbours; true when it moved the pair.
bool update_pair(const outage::OutageSequenceProblem& problem, std::vector<Vec2>& x, std::size_t k) {
  const Vec2& a = x[2 * k - 2];
  const Vec2& b = x[2 * k + 1];
  Vec2& u = x[2 * k - 1];
  Vec2& v = x[2 * k];
  const double own = (v - u).norm();
  outage::OutageSequenceProblem pair;
  pair.start = a;
  pair.goal = b;
  pair.disks = {problem.disks[k - 1], problem.disks[k]};
  pair.limits.max_piece = problem.limits.max_piece;
  if (std::isfinite(problem.limits.total)) {
    const double budget = std::max(0.0, problem.limits.total - (outage_total(x) - own));
    pair.limits.max_piece = std::min(pair.limits.max_piece, budget);
  }
  if (!outage::outage_sequence_feasible(pair)) return false;
  outage::OutageOptimum best;
  try {
    best = outage::solve_outage_sequence(pair);
  } catch (const std::invalid_argument&) {
    return false;  // no strictly feasible point: the pair's leg is pinned at its limit
  }
  const double before = (u - a).norm() + own + (b - v).norm();
  if (!(best.length < before)) return false;
  if (!problem.disks[k - 1].contains(best.points[1]) || !problem.disks[k].contains(best.points[2])) return false;
  if ((best.points[2] - best.points[1]).norm() > pair.limits.max_piece) return false;
  u = best.points[1];
  v = best.points[2];
  return true;
}

}  // namespace

OutageAlternatingResult alternate_outage_pairs(const outage::OutageSequenceProblem& problem,
                                               const AlternatingOptions& options) {
  if (problem.disks.empty()) throw std::invalid_argument("alternate_outage_pairs: no disks");
  OutageAlternatingResult r;
  r.points = centre_line_start(problem);
  r.length = polyline_length(r.points);
  r.converged = false;
  while (r.iterations < options.max_iterations) {
    ++r.iterations;
    for (std::size_t k = 1; k < problem.disks.size(); ++k) update_pair(problem, r.points, k);
    const double length = polyline_length(r.points);
    const bool small = r.length - length <= options.tolerance * r.length;
    r.length = length;
    if (small) {
      r.converged = true;
      break;
    }
  }
  return r;
}

}  // namespace cellfly::core::paper
