#pragma once

#include <vector>

#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/geometry/lens.hpp"

namespace cellfly::verify {

using core::SequenceProblem;
using core::Vec2;

/// How far a path u_0..u_N is from feasible for P3(B), in metres.
struct FeasibilityCheck {
  bool feasible = false;       ///< right endpoints and every handover in its lens (tolerance.hpp)
  double max_violation = 0.0;  ///< max over handovers and disks of |u - g| - R (> 0: outside)
  int worst_point = -1;        ///< index n of the point with the largest violation
  bool endpoints_ok = false;   ///< u_0 = start and u_N = goal exactly
};

FeasibilityCheck check_feasibility(const SequenceProblem& problem, const std::vector<Vec2>& points);

/// The point of the lens nearest to p (p itself when inside, with tolerance).
Vec2 project_onto_lens(const geometry::Lens& lens, const Vec2& p);

/// Moves every handover point outside its lens (beyond tolerance) to the lens's nearest point.
/// Returns how many points moved.
int clamp_into_lenses(const SequenceProblem& problem, std::vector<Vec2>& points);

}  // namespace cellfly::verify
