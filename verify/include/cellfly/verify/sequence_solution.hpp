#pragma once

#include <limits>
#include <string>
#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::verify {

using core::SequenceProblem;
using core::Vec2;

/// An exact solver's answer to P3(B) for one sequence.
struct SequenceSolution {
  std::string solver;        ///< "ipopt", "nlopt-slsqp", ...
  bool success = false;      ///< the solver reports convergence
  std::string status;        ///< the solver's own status name
  std::vector<Vec2> points;  ///< u_0..u_N
  double length = 0.0;
  long iterations = 0;
  double kkt_error = 0.0;  ///< solver-reported optimality error, where it has one
  double wall_time_s = 0.0;

  double primal_infeasibility = 0.0;  ///< final solve's constraint violation (inf_pr), scaled units
  double dual_infeasibility = 0.0;    ///< final solve's stationarity error (inf_du), scaled units
  bool feasible = false;              ///< the returned points pass check_feasibility
  double max_violation = 0.0;         ///< of the returned points, metres (> 0: outside a disk)
  int clamped_points = 0;             ///< handover points moved into their lens after the solve
  std::string formulation;            ///< how the answer was obtained (stages, polish)
  /// y_1..y_N, |y_n| <= 1: the solver's dual point (from its smoothed multipliers), for
  /// dual_lower_bound / the hint of dual_bound_from_path (empty when the solver has none).
  std::vector<Vec2> multipliers;
  /// dual_lower_bound(problem, multipliers) as computed by the solver (-inf without multipliers).
  double lower_bound = -std::numeric_limits<double>::infinity();
};

/// |a - b| / max(|a|, |b|, 1e-300): the agreement measure used across the layer.
double relative_difference(double a, double b);

}  // namespace cellfly::verify
