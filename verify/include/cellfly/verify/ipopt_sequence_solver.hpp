#pragma once

#include <string>
#include <vector>

#include "cellfly/verify/sequence_solution.hpp"

namespace cellfly::verify {

/// Ipopt on P3(B) (docs/math.md section 2 "Association sequences") with exact first and second derivatives.
/// Zero-length legs make the length non-differentiable (and the epigraph form lose LICQ), so each leg is
/// smoothed to sqrt(|d|^2 + eps^2), eps is driven down `eps_schedule` over warm-started solves,
/// and a final polish solves the exact length with the vanished legs' points merged into one
/// variable; the answer's points are then placed exactly (handover_snap.hpp). docs/verification.md
/// explains the choices.
struct IpoptSettings {
  /// Smoothing of the first stages, in units of the largest radius of the sequence.
  std::vector<double> eps_schedule{1e-3};
  /// Polishes tried in turn: smoothed legs shorter than factor * eps count as vanished.
  std::vector<double> merge_factors{4.0, 32.0, 256.0};
  double polish_eps = 1e-7;  ///< smoothing kept in the polish (removes the kink of a leg that vanishes unmerged)
  /// Weight of (w / 2) |x - x_smoothed|^2 in the polish (scaled units): the length is flat along
  /// non-turning handovers, and without it Newton steps there are unbounded.
  double polish_proximal = 1e-6;
  double refine_factor = 0.1;  ///< eps shrinks by this while no polish is certified
  int max_refinements = 1;
  double gap_tolerance = 1e-9;     ///< relative certified gap (dual bound) that ends the search
  double tol = 1e-9;               ///< Ipopt's tol (and constr_viol_tol) in the polish
  double smoothed_tol = 1e-4;      ///< Ipopt's tol in the smoothed stages (they only locate the answer)
  int max_iterations = 300;        ///< per smoothed stage
  int max_polish_iterations = 60;  ///< per polish (a polish that needs more has merged wrongly)
  /// Stages started from a previous answer: barrier start and strategy.
  double warm_start_mu = 1e-8;
  std::string warm_mu_strategy = "monotone";
  std::string mu_strategy = "adaptive";  ///< first stage
};

/// The global optimum of P3(B) (convex) by Ipopt. `warm_start` holds u_1..u_{N-1} (e.g. the
/// planner's handover points) or is null. The returned points are checked (and clamped into
/// their lens when a hair outside); `length` is their polyline length. Throws
/// std::invalid_argument for an ill-posed problem (empty lens, start or goal outside its disk).
SequenceSolution solve_with_ipopt(const SequenceProblem& problem, const std::vector<Vec2>* warm_start = nullptr,
                                  const IpoptSettings& settings = {});

}  // namespace cellfly::verify
