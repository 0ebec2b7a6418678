#pragma once

#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::verify {

using core::SequenceProblem;
using core::Vec2;

/// Places the handover points of a near-optimal path exactly where Proposition 1 says an
/// optimum has them. An interior-point answer stops a few 1e-8 of the radius short of its
/// active constraints: its length is right to ~1e-15 but its turning points miss their corner,
/// and its non-turning points their neighbours' segment, by micrometres. Each move below is
/// refused when it lengthens the path beyond rounding:
/// - corners: a point within 1e-6 R of a corner of its lens, whose neighbours' segment misses
///   the lens, moves onto the corner;
/// - touches: a run of coincident points (a vanished leg) touching one circle only (docs/math.md
///   section 4 "Proposition 1 and KKT": Proposition 1 does not cover it) slides along that circle to its exact
///   minimiser (golden section on the angle, within 1e-5 rad), when it stays in every lens of
///   the run;
/// - stretches: between consecutive anchors (start, goal, those corners, points next to a
///   vanished leg or bent by more than 1e-4) the points move onto the anchors' segment, a
///   stretch at a time, when every moved point stays in its lens;
/// - sweeps of block minimisers (each u_n to the minimiser of |u - u_{n-1}| + |u - u_{n+1}|
///   over its lens nearest to it) while a point moves by more than 1e-12 R, at most
///   `max_sweeps` times; then touches and stretches once more.
/// Returns the number of points moved.
int snap_handovers(const SequenceProblem& problem, std::vector<Vec2>& points, int max_sweeps = 8);

}  // namespace cellfly::verify
