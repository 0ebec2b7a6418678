#include "cellfly/verify/verifier.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/path_result.hpp"
#include "cellfly/core/sequence_exact/dual_bound.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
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
    case SequenceVerdict::CertifiedOptimal: return "certified-optimal-for-sequence";
    case SequenceVerdict::Suboptimal: return "suboptimal";
    case SequenceVerdict::SolverDisagreement: return "solver-disagreement";
  }
  return "unknown";
}

SequenceVerification verify_sequence(const SequenceProblem& problem, const std::vector<int>& sequence,
                                     const core::paper::AlternatingResult& planner,
                                     const std::vector<NamedSolver>& solvers, const VerifyOptions& options) {
  SequenceVerification v;
  v.sequence = sequence;
  v.planner_length = planner.length;
  v.planner_iterations = planner.iterations;
  v.planner_converged = planner.converged;
  v.planner_points = planner.points;
  const std::vector<Vec2> warm(planner.points.begin() + 1, planner.points.end() - 1);
  for (const NamedSolver& s : solvers) v.solutions.push_back(s.solve(problem, warm));

  // The proved bound: the dual at the directions of every path we have, the best of them.
  v.lower_bound = (problem.goal - problem.start).norm();
  auto bound_at = [&](const std::vector<Vec2>& points) {
    if (points.size() != problem.disks.size() + 1) return;
    const double lb = core::sequence_exact::dual_lower_bound(
        problem, core::sequence_exact::leg_directions(problem, points));
    v.lower_bound = std::max(v.lower_bound, lb);
  };
  bound_at(planner.points);
  for (const SequenceSolution& s : v.solutions) {
    bound_at(s.points);
    // A solver's own dual point (its multipliers, repaired where legs vanish) is as valid.
    if (std::isfinite(s.lower_bound)) v.lower_bound = std::max(v.lower_bound, s.lower_bound);
  }

  v.optimum = v.solutions.empty() ? planner.length : v.solutions.front().length;
  for (const SequenceSolution& a : v.solutions) {
    for (const SequenceSolution& b : v.solutions) {
      if (a.success && b.success) v.solver_spread = std::max(v.solver_spread, relative_difference(a.length, b.length));
    }
  }
  v.certified_gap = std::max(0.0, v.planner_length - v.lower_bound);
  v.relative_gap = v.planner_length > 0.0 ? v.certified_gap / v.planner_length : 0.0;
  v.planner_certificate = geometry::certify_path(problem.start, problem.goal, problem.disks, planner.points,
                                                 options.certificate_tolerance);
  if (!v.solutions.empty() && v.solutions.front().points.size() == problem.disks.size() + 1) {
    v.optimum_certificate = geometry::certify_path(problem.start, problem.goal, problem.disks,
                                                   v.solutions.front().points, options.certificate_tolerance);
  }
  if (v.solver_spread > options.agreement_tolerance) {
    v.verdict = SequenceVerdict::SolverDisagreement;
  } else if (v.relative_gap <= options.optimality_tolerance) {
    v.verdict = SequenceVerdict::CertifiedOptimal;
  } else {
    v.verdict = SequenceVerdict::Suboptimal;
  }
  return v;
}

VerificationReport verify_scenario(const core::Scenario& scenario, const core::paper::SequenceSearchOptions& search,
                                   const VerifyOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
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
    const core::paper::AlternatingResult path = core::paper::alternate_handovers(problem, iteration);
    report.sequences.push_back(verify_sequence(problem, c.sequence, path, solvers, options));
  }
  const SequenceVerification& best = report.sequences.front();
  report.verdict = std::string(to_string(best.verdict));
  report.wall_time_s = seconds_since(t0);
  return report;
}

}  // namespace cellfly::verify
