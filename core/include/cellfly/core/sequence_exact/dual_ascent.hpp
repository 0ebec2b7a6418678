#pragma once

#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core::sequence_exact {

struct DualAscent {
  std::vector<Vec2> y;           ///< the best y met, each |y_n| <= 1
  double bound = 0.0;            ///< LB(y) of dual_bound.hpp at that y (plain double arithmetic)
  std::vector<Vec2> minimisers;  ///< w_1..w_{N-1}: the lens points attaining LB at that y
  int steps = 0;                 ///< supergradient steps taken
};

/// Improves a dual point of docs/math.md section 5 "Dual lower bound" by projected supergradient ascent on
/// LB(y): a supergradient in y_n is the n-th leg w_n - w_{n-1} of the path through the lens
/// minimisers, the step is Polyak's towards `target` (a primal length, e.g. of the path y came
/// from), and each y_n is projected back onto the unit disk. Only legs with movable[n] != 0
/// move (every leg when `movable` is empty). Stops after max_steps or once LB is within 1e-13
/// of the target. Any y gives a valid bound, so the steps affect tightness only.
DualAscent ascend_dual_bound(const SequenceProblem& problem, std::vector<Vec2> y, double target, int max_steps,
                             const std::vector<char>& movable = {});

}  // namespace cellfly::core::sequence_exact
