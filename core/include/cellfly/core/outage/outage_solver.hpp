#pragma once

#include <vector>

#include "cellfly/core/outage/outage_problem.hpp"

namespace cellfly::core::outage {

struct OutageSolveOptions {
  double gap_tolerance = 1e-9;  ///< certified when length - lower_bound <= this * length
  int max_stages = 40;          ///< barrier parameter reductions
  int max_newton_steps = 80;    ///< Newton steps per stage
};

/// The optimum of one outage sequence problem, with its proved lower bound.
struct OutageOptimum {
  std::vector<Vec2> points;  ///< x_0..x_M (outage_problem.hpp); u_k == v_k where no outage is taken
  double length = 0.0;
  double lower_bound = 0.0;  ///< outage_bound.hpp, or sequence_exact's bound at zero tolerance
  bool certified = false;    ///< length - lower_bound within the gap tolerance
  int newton_steps = 0;
};

/// Whether the sequence can meet the limits at all: the start in the first disk, the goal in
/// the last one (unless `goal_anywhere`), every gap between consecutive disks at most
/// max_piece and the gaps together at most total (with the disks' hot-path tolerance).
bool outage_sequence_feasible(const OutageSequenceProblem& problem, bool goal_anywhere = false);

/// Solves the convex outage sequence problem. With a limit of zero it is P3(B) (every u_k =
/// v_k in the lens) and sequence_exact::solve_sequence_exactly solves it. Otherwise a primal
/// log-barrier Newton method: in-disk legs with their epigraph variable eliminated in closed
/// form as in sequence_exact's barrier, outage legs with an explicit epigraph variable tau_k
/// (second-order cone |v_k - u_k| <= tau_k), tau_k <= max_piece and sum tau_k <= total as
/// log barriers; the dual estimate of each stage gives outage_lower_bound, and it stops when
/// the gap is below the tolerance. The goal may lie outside the last disk (prefix bounds).
/// Throws std::invalid_argument when the problem has no strictly feasible point (an empty
/// sequence, the start outside the first disk, a gap above a limit, or a gap equal to it).
OutageOptimum solve_outage_sequence(const OutageSequenceProblem& problem, const OutageSolveOptions& options = {});

}  // namespace cellfly::core::outage
