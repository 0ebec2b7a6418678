#pragma once

#include <vector>

#include "cellfly/core/outage/outage_problem.hpp"
#include "cellfly/core/paper/alternating_iteration.hpp"

namespace cellfly::core::paper {

struct OutageAlternatingResult {
  std::vector<Vec2> points;  ///< x_0..x_M of the outage problem (outage_problem.hpp)
  double length = 0.0;
  long iterations = 0;    ///< sweeps performed
  bool converged = true;  ///< false when max_iterations stopped it
};

/// The paper's alternating iteration extended to outage legs (docs/outage.md, "The paper's
/// iteration with outage legs"). A handover becomes a pair (u_k in D_k, v_k in D_{k+1});
/// u_k = v_k is an ordinary handover in the lens. From the centre-line start (u_k = v_k on the
/// lens's chord of the line of centres where the disks overlap, else the disks' nearest points),
/// each sweep moves every pair in turn to the optimum of its two-point subproblem given its
/// neighbours a = x_{2k-2} and b = x_{2k+1}:
///     min |a - u| + |u - v| + |v - b|,  u in D_k, v in D_{k+1},  |u - v| <= min(D, B - other legs),
/// solved exactly (outage::solve_outage_sequence on the two disks); an update that does not
/// shorten the path is refused. Every iterate meets the limits, so the answer is a feasible
/// path, not in general the optimum (the total limit couples the pairs, and coordinate descent
/// on a sum of norms can stop short). Stops when a sweep improves the length by less than
/// options.tolerance (relative). The sequence must be feasible (outage::outage_sequence_feasible).
OutageAlternatingResult alternate_outage_pairs(const outage::OutageSequenceProblem& problem,
                                               const AlternatingOptions& options = {});

}  // namespace cellfly::core::paper
