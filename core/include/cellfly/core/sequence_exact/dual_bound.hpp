#pragma once

#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core::sequence_exact {

/// The dual lower bound of docs/math.md section 5 "Dual lower bound" on P3(B):
///   LB(y) = y_N . goal - y_1 . start + sum_{n=1..N-1} min_{u in lens n} (y_n - y_{n+1}) . u,
/// valid for any y_1..y_N (one per leg) with |y_n| <= 1. The one routine of the project
/// (geometry::dual_lower_bound): evaluated with directed rounding, so the returned double is
/// at most the exact LB(y / max(1, max |y_n|)), and so at most every path's length for B.
double dual_lower_bound(const SequenceProblem& problem, const std::vector<Vec2>& y);

/// Dual directions read off a feasible path u_0..u_N: the unit direction of every leg of
/// non-zero length; each run of zero-length legs takes the direction of the leg before it up
/// to some split and that of the leg after it from there, the split that maximises the bound.
/// The bound is then tight when the path is optimal and bends at corners of its lenses.
std::vector<Vec2> leg_directions(const SequenceProblem& problem, const std::vector<Vec2>& points);

}  // namespace cellfly::core::sequence_exact
