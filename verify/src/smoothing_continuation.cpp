#include "smoothing_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cellfly/verify/dual_bound.hpp"
#include "cellfly/verify/handover_snap.hpp"
#include "cellfly/verify/path_feasibility.hpp"

namespace cellfly::verify::detail {

namespace {

int vanished_legs(const std::vector<int>& groups) {
  int count = 0;
  for (std::size_t n = 1; n < groups.size(); ++n) count += groups[n] == groups[n - 1] ? 1 : 0;
  return count;
}

struct Candidate {
  std::vector<Vec2> points;
  double length = 0.0;
  StageResult stage;
  bool polished = false;
  int merged = 0;
  int clamped = 0;
  int snapped = 0;
};

}  // namespace

ContinuationResult solve_by_continuation(const SequenceProblem& problem, const std::vector<Vec2>* warm_start,
                                         const ContinuationSettings& settings, const StageSolver& solve) {
  if (settings.eps_schedule.empty()) throw std::invalid_argument("solve_by_continuation: empty eps schedule");
  const SequenceChain chain(problem);
  ContinuationResult out;
  auto run = [&](const SequenceChain& c, const std::vector<double>& x0, double eps, bool near) {
    StageResult r =
        c.variable_count() > 0 ? solve(c, x0, eps, near) : StageResult{x0, true, "no variables", 0, 0.0, 0.0, {}};
    if (r.x.size() != x0.size()) r.x = x0;
    ++out.stages;
    out.iterations += r.iterations;
    out.stage_log += (out.stage_log.empty() ? "" : " ") + std::string(eps > 0.0 ? "s" : "p") +
                     std::to_string(r.iterations) + (r.ok ? "" : "!");
    return r;
  };

  // Smoothed stages.
  std::vector<double> x = chain.variables_from(warm_start);
  StageResult smoothed;
  double eps = settings.eps_schedule.front();
  bool near = false;
  for (const double e : settings.eps_schedule) {
    eps = e;
    smoothed = run(chain, x, eps, near);
    x = smoothed.x;
    near = true;
  }

  Candidate best;
  best.length = std::numeric_limits<double>::infinity();
  auto consider = [&](Candidate c) {
    c.clamped = clamp_into_lenses(problem, c.points);
    c.snapped = snap_handovers(problem, c.points);
    if (c.snapped > 0) c.clamped += clamp_into_lenses(problem, c.points);
    c.length = core::polyline_length(c.points);
    // Shortest first, but within 1e-12 relative a converged stage's answer beats one from a
    // stage that stopped early (its status is the one reported).
    const double tie = 1e-12 * std::max(c.length, 1e-300);
    const bool better = c.stage.ok == best.stage.ok ? c.length < best.length
                        : c.stage.ok                ? c.length <= best.length + tie
                                                    : c.length < best.length - tie;
    if (better || !std::isfinite(best.length)) best = std::move(c);
  };
  DualBound bound;
  bound.lower_bound = -std::numeric_limits<double>::infinity();

  for (int round = 0;; ++round) {
    const std::vector<Vec2> hint = chain.leg_multipliers(x.data(), eps);
    const std::vector<Vec2> smoothed_points = chain.points(x.data());
    consider({smoothed_points, 0.0, smoothed, false, 0, 0, 0});
    out.final_eps = eps;

    // Exact polishes: vanished legs merged, every other leg smooth at eps = 0.
    bool certified = false;
    std::vector<int> tried;
    for (const double factor : settings.merge_factors) {
      const std::vector<int> groups = chain.coincident_groups(x.data(), factor * eps);
      if (groups == tried) continue;
      tried = groups;
      const SequenceChain merged(problem, &groups);
      const StageResult polish = run(merged, merged.variables_from(&smoothed_points), settings.polish_eps, true);
      // Every polish answer is a path (clamped into the lenses): the shortest one is kept.
      consider({merged.points(polish.x.data()), 0.0, polish, true, vanished_legs(groups), 0, 0});
      if (polish.ok) {
        const std::vector<Vec2> exact = merged.exact_multipliers(polish.x.data(), polish.multipliers);
        const DualBound b = dual_bound_from_path(problem, best.points, &exact);
        if (b.lower_bound > bound.lower_bound) bound = b;
      }
      const DualBound b = dual_bound_from_path(problem, best.points, &hint);
      if (b.lower_bound > bound.lower_bound) bound = b;
      // Certified by the bound and produced by a converged stage: a polish that stopped early
      // (iteration cap) leaves the next merge factor and the refinement to try.
      certified = best.length - bound.lower_bound <= settings.gap_tolerance * best.length && best.stage.ok;
      if (certified) break;
    }
    if (certified || round >= settings.max_refinements) break;

    eps *= settings.refine_factor;
    smoothed = run(chain, x, eps, true);
    x = smoothed.x;
  }

  out.points = std::move(best.points);
  out.dual = std::move(bound.y);
  out.lower_bound = bound.lower_bound;
  out.success = best.stage.ok;
  out.status = best.stage.status;
  out.primal_infeasibility = best.stage.primal_infeasibility;
  out.dual_infeasibility = best.stage.dual_infeasibility;
  out.polished = best.polished;
  out.merged_legs = best.merged;
  out.clamped_points = best.clamped;
  out.snapped_moves = best.snapped;
  return out;
}

SequenceSolution to_solution(const SequenceProblem& problem, ContinuationResult result, std::string solver) {
  SequenceSolution s;
  s.solver = std::move(solver);
  s.status = std::move(result.status);
  s.iterations = result.iterations;
  s.primal_infeasibility = result.primal_infeasibility;
  s.dual_infeasibility = result.dual_infeasibility;
  s.kkt_error = std::max(result.primal_infeasibility, result.dual_infeasibility);
  s.clamped_points = result.clamped_points;
  s.length = core::polyline_length(result.points);
  const FeasibilityCheck check = check_feasibility(problem, result.points);
  s.feasible = check.feasible;
  s.max_violation = check.max_violation;
  s.success = result.success && check.feasible;
  s.lower_bound = result.lower_bound;
  s.formulation = std::to_string(result.stages) + " stages, final eps " + std::to_string(result.final_eps) + ", " +
                  (result.polished ? "exact polish (" + std::to_string(result.merged_legs) + " vanished legs merged)"
                                   : std::string("smoothed answer"));
  s.formulation += ", " + std::to_string(result.snapped_moves) + " snap moves [" + result.stage_log + "]";
  s.points = std::move(result.points);
  s.multipliers = std::move(result.dual);
  return s;
}

}  // namespace cellfly::verify::detail
