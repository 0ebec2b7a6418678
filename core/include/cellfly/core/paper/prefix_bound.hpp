#pragma once

#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core::paper {

/// A proved lower bound on the length of every path start -> goal that passes the lenses of
/// `prefix.disks` in order (the goal need not lie in the last disk): the dual bound of
/// docs/math.md section 5 "Dual lower bound" with y taken from the directions of `points` (u_0..u_{k-1}) and
/// a final direction towards the real goal. Valid for any points; tight when they are optimal.
double prefix_lower_bound(const SequenceProblem& prefix, const std::vector<Vec2>& points);

}  // namespace cellfly::core::paper
