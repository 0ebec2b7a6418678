#pragma once

#include <limits>
#include <string>
#include <vector>

#include "cellfly/core/outage/outage_search.hpp"
#include "cellfly/core/plan_result.hpp"
#include "cellfly/verify/sequence_solution.hpp"
#include "cellfly/verify/verifier.hpp"

namespace cellfly::verify {

/// What `cellfly verify` establishes about an answer of the outage method (docs/outage.md,
/// "Verification"): its sequence's problem PO(B) solved by the exact solver and cross-checked
/// by Ipopt and NLopt, the proved bracket, and the path's outage pieces measured against the union.
struct OutageVerification {
  std::vector<int> sequence;
  double planner_length = 0.0;
  /// The exact barrier solver (reference, "outage-barrier"), Ipopt, NLopt (points x_0..x_M).
  std::vector<SequenceSolution> solutions;
  double optimum = 0.0;  ///< the reference solver's length

  // -- rigorous: directed rounding
  double lower_bound = 0.0;    ///< the reference solver's proved dual bound (outage_bound.hpp)
  double upper_bound = 0.0;    ///< the path's length rounded up
  double certified_gap = 0.0;  ///< upper_bound - lower_bound, rounded up (>= 0)
  double relative_gap = 0.0;   ///< certified_gap / upper_bound
  /// min(the search's pruned prefix bounds, lower_bound): no path meeting the limits, through
  /// any sequence, is shorter (docs/math.md section 11). NaN when not available.
  double global_lower_bound = std::numeric_limits<double>::quiet_NaN();

  // -- exact against the union (core::measure_outage_pieces); the limits are a check
  bool endpoints = false;              ///< the path starts at the start and ends at the goal, exactly
  core::OutageReport outages;          ///< every maximal piece of the path outside the union
  std::vector<bool> piece_within_max;  ///< per piece: core::pieces_within_max (1e-9 s slack)
  bool limits_met = false;             ///< core::meets_limits (1e-9 s slack)

  // -- numerical checks
  double solver_spread = 0.0;  ///< largest relative difference between successful solvers
  bool solvers_agree = true;   ///< solver_spread <= agreement_tolerance, every solver successful

  /// "optimal-for-sequence": endpoints, limits met, and relative_gap <= optimality_tolerance;
  /// "limits-not-met"; "unproved" (the bracket does not close).
  std::string verdict;
  /// optimal-for-sequence and the path within the optimality tolerance of global_lower_bound.
  bool optimal_over_all_sequences = false;
};

/// Verifies an outage plan (core::outage::OutagePlanner's answer for `scenario`): solves its
/// sequence's problem with the three solvers, measures the path's pieces, and reruns the
/// search (`search`, the limits taken from the scenario) for the bound over all sequences.
/// An infeasible plan gives verdict "infeasible" and nothing else.
OutageVerification verify_outage_plan(const core::Scenario& scenario, const core::PlanResult& plan,
                                      const core::outage::OutageSearchOptions& search,
                                      const VerifyOptions& options = {});

}  // namespace cellfly::verify
