#include "cellfly/verify/outage_verifier.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/outage/outage_solver.hpp"
#include "cellfly/core/outage_pieces.hpp"
#include "cellfly/geometry/dual_bound.hpp"
#include "cellfly/verify/outage_nlp.hpp"

namespace cellfly::verify {

namespace {

SequenceSolution solve_with_outage_barrier(const core::outage::OutageSequenceProblem& problem) {
  const auto t0 = std::chrono::steady_clock::now();
  SequenceSolution s;
  s.solver = "outage-barrier";
  const core::outage::OutageOptimum opt = core::outage::solve_outage_sequence(problem);
  s.success = opt.certified;
  s.status = opt.certified ? "certified" : "uncertified";
  s.points = opt.points;
  s.length = opt.length;
  s.lower_bound = opt.lower_bound;
  s.iterations = opt.newton_steps;
  s.kkt_error = opt.length - opt.lower_bound;
  const OutagePathCheck check = check_outage_path(problem, opt.points);
  s.feasible = check.feasible;
  s.max_violation = check.max_violation;
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace

OutageVerification verify_outage_plan(const core::Scenario& scenario, const core::PlanResult& plan,
                                      const core::outage::OutageSearchOptions& search, const VerifyOptions& options) {
  OutageVerification v;
  if (!plan.feasible()) {
    v.verdict = "infeasible";
    return v;
  }
  v.sequence = plan.sequence;
  v.planner_length = core::polyline_length(plan.waypoints);
  const core::outage::OutageLengths limits = core::outage::outage_lengths(scenario);
  const core::outage::OutageSequenceProblem problem =
      core::outage::make_outage_problem(scenario, plan.sequence, limits);

  v.solutions.push_back(solve_with_outage_barrier(problem));
  v.solutions.push_back(solve_outage_with_ipopt(problem));
  v.solutions.push_back(solve_outage_with_nlopt(problem));
  v.optimum = v.solutions.front().length;
  bool all_succeeded = true;
  for (const SequenceSolution& a : v.solutions) {
    all_succeeded = all_succeeded && a.success;
    for (const SequenceSolution& b : v.solutions) {
      if (a.success && b.success) v.solver_spread = std::max(v.solver_spread, relative_difference(a.length, b.length));
    }
  }
  v.solvers_agree = all_succeeded && v.solver_spread <= options.agreement_tolerance;

  v.lower_bound = v.solutions.front().lower_bound;
  v.upper_bound = geometry::polyline_length_enclosure(plan.waypoints).upper;
  v.certified_gap =
      std::max(0.0, std::nextafter(v.upper_bound - v.lower_bound, std::numeric_limits<double>::infinity()));
  v.relative_gap = v.upper_bound > 0.0 ? v.certified_gap / v.upper_bound : 0.0;

  v.endpoints =
      plan.waypoints.size() >= 2 && plan.waypoints.front() == scenario.start && plan.waypoints.back() == scenario.goal;
  v.outages = core::outage_report(scenario.disks(), plan.waypoints, scenario.uav.speed, scenario.outage);
  v.piece_within_max = core::pieces_within_max(v.outages);
  v.limits_met = core::meets_limits(v.outages);

  const double tol = options.optimality_tolerance;
  if (!v.endpoints || !v.limits_met) {
    v.verdict = "limits-not-met";
  } else if (v.certified_gap <= tol * v.upper_bound) {
    v.verdict = "optimal-for-sequence";
  } else {
    v.verdict = "unproved";
  }

  core::outage::OutageSearchOptions rerun = search;
  rerun.limits = limits;
  const core::outage::OutageSearchResult all = core::outage::search_outage_sequences(scenario, rerun);
  if (all.found) {
    v.global_lower_bound = std::min(all.pruned_bound, all.best.lower_bound);
    v.optimal_over_all_sequences =
        v.verdict == "optimal-for-sequence" && v.upper_bound - v.global_lower_bound <= tol * v.upper_bound;
  }
  return v;
}

}  // namespace cellfly::verify
