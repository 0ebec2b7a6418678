#pragma once

#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core::sequence_exact {

struct BarrierOptions {
  double gap_tolerance = 1e-11;  ///< stop when (length - lower bound) <= this * length
  int max_stages = 40;           ///< barrier parameter reductions
  int max_newton_steps = 60;     ///< Newton steps per stage
};

struct BarrierResult {
  std::vector<Vec2> points;  ///< u_0..u_N, strictly inside the lenses that have an interior
  double length = 0.0;
  double lower_bound = 0.0;  ///< dual bound (dual_bound.hpp) from the barrier's dual estimate
  std::vector<Vec2> dual;    ///< the y that gives lower_bound (empty when none did)
  int stages = 0;
  int newton_steps = 0;
};

/// P3(B) as the convex program it is (docs/math.md section 2 "Association sequences"), solved by a primal
/// log-barrier method: each leg's epigraph variable is eliminated in closed form (t = mu + sqrt(mu^2 + r^2)),
/// leaving a smooth strictly convex function of u_1..u_{N-1} whose Hessian is block
/// tridiagonal (2x2 blocks), so a Newton step costs O(N). The dual estimate y_n = d_n / t_n
/// (|y_n| < 1) gives a proved lower bound at every stage; the method stops when the gap is
/// below the tolerance. Lenses that are a single point (tangent disks) are held fixed.
/// Handles every case, including optima that touch a disk at a point of one circle only.
BarrierResult solve_by_barrier(const SequenceProblem& problem, const BarrierOptions& options = {});

}  // namespace cellfly::core::sequence_exact
