#pragma once

#include <string_view>
#include <vector>

#include "cellfly/verify/sequence_solution.hpp"

namespace cellfly::verify {

/// The NLopt algorithms offered as an independent second solver of P3(B).
enum class NloptAlgorithm {
  Slsqp,   ///< LD_SLSQP (sequential quadratic programming, gradients)
  Ccsaq,   ///< LD_CCSAQ (conservative convex separable approximations, gradients)
  Cobyla,  ///< LN_COBYLA (linear approximations, no gradients)
};
std::string_view to_string(NloptAlgorithm algorithm);  ///< "nlopt-slsqp", "nlopt-ccsaq", "nlopt-cobyla"

struct NloptSettings {
  NloptAlgorithm algorithm = NloptAlgorithm::Slsqp;
  /// Gradient methods: the smoothing continuation and merged polish of solve_with_ipopt.
  std::vector<double> eps_schedule{1e-3};
  std::vector<double> merge_factors{4.0, 32.0, 256.0};
  double polish_eps = 1e-7;
  double polish_proximal = 1e-6;
  double xtol_rel = 1e-13;
  double ftol_rel = 1e-15;
  double smoothed_xtol_rel = 1e-11;  ///< gradient methods' smoothed stages (they only locate the answer)
  double smoothed_ftol_rel = 1e-13;
  double constraint_tol = 1e-13;  ///< per disk constraint (|x - c|^2 - r^2, scaled units)
  int max_evaluations = 4000;     ///< per stage
  /// COBYLA: the exact length (no smoothing), restarted with these initial steps (scaled units).
  std::vector<double> cobyla_steps{1e-2, 1e-4, 1e-6};
  int cobyla_max_evaluations = 20000;  ///< per restart
};

/// P3(B) by NLopt. `warm_start` holds u_1..u_{N-1} or is null. A `roundoff_limited` stop keeps
/// its point when that point is feasible (status "ROUNDOFF_LIMITED"; statuses are NLopt's result names). The returned
/// points are checked and clamped into their lenses; `length` is their polyline length. NLopt gives no constraint
/// multipliers, so `lower_bound` comes from the smoothed stages' leg multipliers (gradient methods) or is -inf
/// (COBYLA). Throws std::invalid_argument for an ill-posed problem.
SequenceSolution solve_with_nlopt(const SequenceProblem& problem, const std::vector<Vec2>* warm_start = nullptr,
                                  const NloptSettings& settings = {});

}  // namespace cellfly::verify
