#pragma once

#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::verify {

using core::SequenceProblem;
using core::Vec2;

/// A dual point of docs/math.md section 5 "Dual lower bound" for P3(B) and its bound,
///   LB(y) = y_N . t - y_1 . s + sum_{n=1..N-1} min_{u in Lambda_n} (y_n - y_{n+1}) . u,
/// evaluated by the project's one routine, core::sequence_exact::dual_lower_bound (directed
/// rounding: `lower_bound` <= the exact LB(y / max(1, max |y_n|)) <= every path's length).
struct DualBound {
  double lower_bound = 0.0;    ///< LB(y), rounded down
  std::vector<Vec2> y;         ///< y_1..y_N, the dual point certifying lower_bound
  double initial_bound = 0.0;  ///< lower_bound before any repair step
  int free_legs = 0;           ///< legs without a direction (vanished), repaired
  int repair_steps = 0;        ///< projected-subgradient steps taken
};

/// LB(y) at y as given (no rescaling of y itself; see core::sequence_exact::dual_lower_bound).
/// Throws std::invalid_argument on a size mismatch.
DualBound dual_lower_bound(const SequenceProblem& problem, const std::vector<Vec2>& y);

struct DualBoundOptions {
  int repair_steps = 60;           ///< cap on projected-subgradient steps
  double vanish_tolerance = 1e-9;  ///< a leg shorter than this times the path length has no direction
  bool repair_all_legs = false;    ///< step every y_n, not only the vanished legs' (for suboptimal paths)
};

/// LB with y_n the unit direction of leg n of `points` (u_0..u_N, a path for the sequence).
/// Vanished legs have no direction: their y_n start from `hint` (e.g. a solver's multipliers,
/// SequenceSolution::multipliers) when given, else from the interpolation of the neighbouring
/// legs' directions, and are then improved by projected supergradient ascent on LB (Polyak
/// steps towards the path's own length). Returns the best bound met.
DualBound dual_bound_from_path(const SequenceProblem& problem, const std::vector<Vec2>& points,
                               const std::vector<Vec2>* hint = nullptr, const DualBoundOptions& options = {});

}  // namespace cellfly::verify
