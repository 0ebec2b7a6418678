#include "cellfly/verify/verifier.hpp"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/path_result.hpp"
#include "cellfly/core/sequence_exact/dual_bound.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/geometry/dual_bound.hpp"
#include "cellfly/verify/dual_bound.hpp"
#include "cellfly/verify/nlp_solvers.hpp"

namespace cellfly::verify {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

SequenceSolution solve_with_bend_points(const SequenceProblem& problem, const std::vector<Vec2>&) {
  const auto t0 = std::chrono::steady_clock::now();
  SequenceSolution s;
  s.solver = "bend-point-graph";
  const core::sequence_exact::SequenceOptimum opt = core::sequence_exact::solve_sequence_exactly(problem);
  s.success = opt.certified;
  s.status = std::string(opt.certified ? "certified" : "uncertified") + " (" +
             std::string(core::sequence_exact::to_string(opt.solver)) + ")";
  s.points = opt.points;
  s.length = opt.length;
  s.iterations = opt.newton_steps;
  s.kkt_error = opt.length - opt.lower_bound;
  s.wall_time_s = seconds_since(t0);
  return s;
}

}  // namespace

std::vector<NamedSolver> default_solvers() {
  std::vector<NamedSolver> solvers{{"bend-point-graph", solve_with_bend_points}};
  append_nlp_solvers(solvers);
  return solvers;
}

std::string_view to_string(SequenceVerdict verdict) {
  switch (verdict) {
    case SequenceVerdict::OptimalForSequence: return "optimal-for-sequence";
    case SequenceVerdict::Suboptimal: return "suboptimal";
    case SequenceVerdict::Unproved: return "unproved";
    case SequenceVerdict::InfeasiblePath: return "infeasible-path";
  }
  return "unknown";
}

namespace {

// Feasibility decided exactly on the doubles, with no tolerance: the endpoints are the
// problem's, and both ends of every leg lie in the leg's closed disk (so, by convexity, does
// the whole leg).
bool exactly_feasible(const geometry::PathCertificate& c) {
  return c.endpoints && !c.legs.empty() &&
         std::all_of(c.legs.begin(), c.legs.end(),
                     [](const geometry::SegmentCheck& l) { return l.from.exactly_inside && l.to.exactly_inside; });
}

// A rigorous upper bound (upward rounding) on how far the points outside their legs' disks lie
// from them; 0 when none is outside.
double max_violation(const SequenceProblem& problem, const std::vector<Vec2>& points,
                     const geometry::PathCertificate& c) {
  using I = CGAL::Interval_nt<false>;
  CGAL::Protect_FPU_rounding<true> upward;
  double worst = 0.0;
  for (std::size_t n = 0; n < c.legs.size() && n + 1 < points.size(); ++n) {
    const geometry::Disk& d = problem.disks[n];
    const std::pair<const Vec2*, bool> ends[] = {{&points[n], c.legs[n].from.exactly_inside},
                                                 {&points[n + 1], c.legs[n].to.exactly_inside}};
    for (const auto& [p, inside] : ends) {
      if (inside) continue;
      const I e = CGAL::sqrt(CGAL::square(I(p->x()) - I(d.center.x())) + CGAL::square(I(p->y()) - I(d.center.y()))) -
                  I(d.radius);
      worst = std::max(worst, e.sup());
    }
  }
  return worst;
}

}  // namespace

SequenceVerification verify_sequence(const SequenceProblem& problem, const std::vector<int>& sequence,
                                     const core::paper::AlternatingResult& planner,
                                     const std::vector<NamedSolver>& solvers, const VerifyOptions& options) {
  SequenceVerification v;
  v.sequence = sequence;
  v.planner_length = planner.length;
  v.planner_iterations = planner.iterations;
  v.planner_converged = planner.converged;
  v.planner_points = planner.points;
  const std::size_t legs = problem.disks.size();
  const std::vector<Vec2> warm(planner.points.begin() + 1, planner.points.end() - 1);
  for (const NamedSolver& s : solvers) v.solutions.push_back(s.solve(problem, warm));

  // The rigorous lower bound: the dual at every candidate y we have (the straight line's, each
  // path's leg directions, each solver's own dual point, each repaired), the best one kept with
  // the y that gives it. Every evaluation rounds down (core::sequence_exact::dual_lower_bound).
  v.lower_bound = -std::numeric_limits<double>::infinity();
  auto consider = [&](std::vector<Vec2> y) {
    if (y.size() != legs) return;
    const double lb = core::sequence_exact::dual_lower_bound(problem, y);
    if (lb > v.lower_bound) {
      v.lower_bound = lb;
      v.dual = std::move(y);
    }
  };
  const Vec2 straight = problem.goal - problem.start;
  consider(std::vector<Vec2>(legs, straight.norm() > 0.0 ? Vec2(straight.normalized()) : Vec2(0.0, 0.0)));
  auto from_path = [&](const std::vector<Vec2>& points, const std::vector<Vec2>* hint) {
    if (points.size() != legs + 1) return;
    consider(core::sequence_exact::leg_directions(problem, points));
    consider(dual_bound_from_path(problem, points, hint).y);
  };
  from_path(planner.points, nullptr);
  for (const SequenceSolution& s : v.solutions) {
    const std::vector<Vec2>* hint = s.multipliers.size() == legs ? &s.multipliers : nullptr;
    if (hint != nullptr) consider(s.multipliers);
    from_path(s.points, hint);
  }

  v.optimum = v.solutions.empty() ? planner.length : v.solutions.front().length;
  for (const SequenceSolution& a : v.solutions) {
    for (const SequenceSolution& b : v.solutions) {
      if (a.success && b.success) v.solver_spread = std::max(v.solver_spread, relative_difference(a.length, b.length));
    }
  }
  v.solvers_agree = v.solver_spread <= options.agreement_tolerance;

  v.planner_certificate =
      geometry::certify_path(problem.start, problem.goal, problem.disks, planner.points, options.certificate_tolerance);
  v.feasible = exactly_feasible(v.planner_certificate);
  v.max_violation_m = v.feasible ? 0.0 : max_violation(problem, planner.points, v.planner_certificate);
  v.within_tolerance = v.planner_certificate.endpoints && v.planner_certificate.handover_regions.pass &&
                       v.planner_certificate.inside.pass;
  const geometry::LengthEnclosure length = geometry::polyline_length_enclosure(planner.points);
  v.upper_bound = length.upper;
  {
    // upper - lower rounded up: upper + (-lower), both exact doubles, one rounding.
    const double gap = v.upper_bound - v.lower_bound;
    v.certified_gap = std::max(0.0, std::nextafter(gap, std::numeric_limits<double>::infinity()));
  }
  v.relative_gap = v.upper_bound > 0.0 ? v.certified_gap / v.upper_bound : 0.0;

  v.optimum_upper = std::numeric_limits<double>::infinity();
  if (!v.solutions.empty() && v.solutions.front().points.size() == legs + 1) {
    // The reference path proves a shorter length only where it is feasible exactly: its
    // handover points are first moved into both their disks by the least steps that do it.
    std::vector<Vec2> reference = v.solutions.front().points;
    std::vector<int> serving(legs);
    std::iota(serving.begin(), serving.end(), 0);
    core::nudge_into_serving_disks(reference, serving, problem.disks);
    v.optimum_certificate =
        geometry::certify_path(problem.start, problem.goal, problem.disks, reference, options.certificate_tolerance);
    v.optimum_feasible = exactly_feasible(v.optimum_certificate);
    v.optimum_upper = geometry::polyline_length_enclosure(reference).upper;
  }
  const double tol = options.optimality_tolerance;
  if (!v.feasible) {
    v.verdict = SequenceVerdict::InfeasiblePath;
  } else if (v.certified_gap <= tol * v.upper_bound) {
    v.verdict = SequenceVerdict::OptimalForSequence;
  } else if (v.optimum_feasible && v.optimum_upper < length.lower * (1.0 - tol)) {
    v.verdict = SequenceVerdict::Suboptimal;
  } else {
    v.verdict = SequenceVerdict::Unproved;
  }
  return v;
}

VerificationReport verify_scenario(const core::Scenario& scenario, const core::paper::SequenceSearchOptions& search,
                                   const VerifyOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (scenario.outage.any() && !core::outage::outage_lengths(scenario).zero()) {
    throw std::invalid_argument("verify_scenario: the scenario has outage limits; verify_outage_plan verifies them");
  }
  VerificationReport report;
  core::paper::PaperPlanner planner(search);
  report.plan = planner.plan(scenario);
  if (!report.plan.feasible()) {
    report.verdict = "infeasible";
    report.wall_time_s = seconds_since(t0);
    return report;
  }
  std::vector<core::paper::EvaluatedSequence> candidates = planner.last_search().evaluated;
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.length < b.length; });
  // The planner's own choice first, whatever its rank among ties.
  auto chosen = std::find_if(candidates.begin(), candidates.end(),
                             [&](const auto& c) { return c.sequence == report.plan.sequence; });
  if (chosen != candidates.end()) std::rotate(candidates.begin(), chosen, chosen + 1);
  if (options.max_sequences > 0 && candidates.size() > options.max_sequences) candidates.resize(options.max_sequences);

  const std::vector<NamedSolver> solvers = default_solvers();
  core::paper::AlternatingOptions iteration = search.iteration;
  for (const auto& c : candidates) {
    const SequenceProblem problem = core::make_sequence_problem(scenario, c.sequence);
    core::paper::AlternatingResult path = core::paper::alternate_handovers(problem, iteration);
    if (c.sequence == report.plan.sequence) {
      // The plan's own points, as reported (placed inside their disks by fill_path).
      path.points = report.plan.waypoints;
    } else {
      // As fill_path places the chosen sequence's: each handover point moved into both its
      // disks by the least steps that do it, where the iteration left it an ulp outside.
      std::vector<int> serving(c.sequence.size());
      std::iota(serving.begin(), serving.end(), 0);
      core::nudge_into_serving_disks(path.points, serving, problem.disks);
    }
    path.length = core::polyline_length(path.points);
    report.sequences.push_back(verify_sequence(problem, c.sequence, path, solvers, options));
  }
  const SequenceVerification& best = report.sequences.front();
  report.verdict = std::string(to_string(best.verdict));
  const std::size_t evaluated = planner.last_search().evaluated.size();
  if (report.sequences.size() == evaluated) {
    // Every simple sequence was evaluated (and is verified here) or extends a partial sequence
    // the search dropped with a proved prefix bound.
    double global = planner.last_search().pruned_bound;
    for (const SequenceVerification& v : report.sequences) global = std::min(global, v.lower_bound);
    report.global_lower_bound = global;
    report.optimal_over_all_sequences =
        best.feasible && best.upper_bound - global <= options.optimality_tolerance * best.upper_bound;
  }
  report.wall_time_s = seconds_since(t0);
  return report;
}

bool verifiable(const core::PlanResult& plan) {
  return plan.feasible() && !plan.sequence.empty() && plan.waypoints.size() == plan.sequence.size() + 1;
}

VerificationReport verify_plan(const core::Scenario& scenario, const core::PlanResult& plan,
                               const VerifyOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  VerificationReport report;
  report.method = plan.method;
  report.plan = plan;
  if (!plan.feasible()) {
    report.verdict = "infeasible";
    report.wall_time_s = seconds_since(t0);
    return report;
  }
  if (!verifiable(plan)) {
    throw std::invalid_argument("verify: the " + plan.method + " method's path is not in association form (" +
                                std::to_string(plan.waypoints.size()) + " waypoints for " +
                                std::to_string(plan.sequence.size()) + " stations): it cannot be verified");
  }
  const SequenceProblem problem = core::make_sequence_problem(scenario, plan.sequence);
  core::paper::AlternatingResult path;
  path.points = plan.waypoints;
  path.length = core::polyline_length(plan.waypoints);
  path.iterations = plan.stats.iterations;
  path.converged = plan.stats.converged;
  report.sequences.push_back(verify_sequence(problem, plan.sequence, path, default_solvers(), options));
  report.verdict = std::string(to_string(report.sequences.front().verdict));
  report.wall_time_s = seconds_since(t0);
  return report;
}

}  // namespace cellfly::verify
