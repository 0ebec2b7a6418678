#pragma once

#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core::paper {

struct AlternatingOptions {
  double tolerance = 1e-12;     ///< stop when a whole a+b cycle improves the length by less (relative)
  long max_iterations = 10000;  ///< cap on sweeps
};

struct AlternatingResult {
  std::vector<Vec2> points;         ///< u_0 = start, u_1..u_{N-1} handovers, u_N = goal
  std::vector<HandoverKind> kinds;  ///< Proposition 1 kind of each handover, from the final path
  double length = 0.0;
  long iterations = 0;    ///< sweeps performed (the paper's Fig. 11 count)
  bool converged = true;  ///< false when max_iterations stopped it
};

/// The paper's Algorithm 1 inner loop for one sequence (docs/math.md section 3 "Alternating iteration"):
/// initial points on boundary "a" of each lens from the polyline through the centres, then sweeps alternating
/// boundary b, a, b, ... Each handover moves to a minimiser of |u - u_{n-1}| + |u - u_{n+1}|
/// over its lens: the crossing of the chord with the sweep's boundary (non-turning), or the
/// better lens corner (turning). An update that would lengthen the path (rounding) is refused.
/// `initial`, when given, replaces the centre-line start (u_1..u_{N-1}, N-1 points).
AlternatingResult alternate_handovers(const SequenceProblem& problem, const AlternatingOptions& options = {},
                                      const std::vector<Vec2>* initial = nullptr);

}  // namespace cellfly::core::paper
