#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cellfly/verify/sequence_chain.hpp"
#include "cellfly/verify/sequence_solution.hpp"

namespace cellfly::verify::detail {

/// One solve of a chain problem at a fixed eps, by some NLP solver.
struct StageResult {
  std::vector<double> x;
  bool ok = false;
  std::string status;
  long iterations = 0;
  double primal_infeasibility = 0.0;
  double dual_infeasibility = 0.0;
  std::vector<double> multipliers;  ///< of the chain's disk constraints (>= 0), when the solver has them
};
/// `near_optimal`: x0 is already close to the answer (a previous stage's), so the solver may
/// start with a small barrier or trust region.
using StageSolver = std::function<StageResult(const SequenceChain& chain, const std::vector<double>& x0, double eps,
                                              bool near_optimal)>;

struct ContinuationSettings {
  std::vector<double> eps_schedule{1e-3};  ///< smoothing of the first stages, scaled units
  /// Polishes tried in turn until one is certified: legs of the smoothed path shorter than
  /// factor * eps are taken as vanished. Near-degenerate vanishing legs (dual |y| close to 1)
  /// stay long under smoothing, hence the larger factors.
  std::vector<double> merge_factors{4.0, 32.0, 256.0};
  double polish_eps = 0.0;       ///< smoothing of the polish (0: the exact length)
  double refine_factor = 1e-2;   ///< eps shrinks by this when a polish is not certified
  int max_refinements = 2;       ///< extra smoothed stages after the schedule
  double gap_tolerance = 1e-10;  ///< relative certified gap that ends the refinement
};

struct ContinuationResult {
  std::vector<Vec2> points;  ///< u_0..u_N, clamped into the lenses
  std::vector<Vec2> dual;    ///< y_1..y_N certifying `lower_bound`
  double lower_bound = 0.0;
  bool success = false;  ///< the stage that produced `points` converged
  std::string status;
  long iterations = 0;  ///< over all stages
  double primal_infeasibility = 0.0;
  double dual_infeasibility = 0.0;
  int stages = 0;
  bool polished = false;  ///< `points` come from an exact (eps = 0) polish
  int merged_legs = 0;    ///< vanished legs merged in that polish
  int clamped_points = 0;
  int snapped_moves = 0;   ///< moves of snap_handovers on `points` (Proposition 1 placement)
  double final_eps = 0.0;  ///< smoothing of the last smoothed stage
  std::string stage_log;   ///< per stage: s (smoothed) or p (polish), iterations, ! if failed
};

/// Smoothed stages down `eps_schedule` (warm-started), then an exact polish on the chain in
/// which the vanished legs' points share one variable, certified by the dual bound with the
/// smoothed multipliers; while the certified gap exceeds gap_tolerance, a smaller eps is tried.
/// Returns the shortest feasible path met and the best bound.
ContinuationResult solve_by_continuation(const SequenceProblem& problem, const std::vector<Vec2>* warm_start,
                                         const ContinuationSettings& settings, const StageSolver& solve);

/// The answer as a SequenceSolution: true polyline length of the returned points, their
/// feasibility check, and a description of the stages (wall time is left to the caller).
SequenceSolution to_solution(const SequenceProblem& problem, ContinuationResult result, std::string solver);

}  // namespace cellfly::verify::detail
