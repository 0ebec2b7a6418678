#include "cellfly/verify/nlopt_sequence_solver.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <nlopt.hpp>

#include "cellfly/verify/path_feasibility.hpp"
#include "smoothing_continuation.hpp"

namespace cellfly::verify {

std::string_view to_string(NloptAlgorithm algorithm) {
  switch (algorithm) {
    case NloptAlgorithm::Slsqp: return "nlopt-slsqp";
    case NloptAlgorithm::Ccsaq: return "nlopt-ccsaq";
    case NloptAlgorithm::Cobyla: return "nlopt-cobyla";
  }
  return "nlopt";
}

namespace {

nlopt::algorithm nlopt_algorithm(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::Slsqp: return nlopt::LD_SLSQP;
    case NloptAlgorithm::Ccsaq: return nlopt::LD_CCSAQ;
    case NloptAlgorithm::Cobyla: return nlopt::LN_COBYLA;
  }
  return nlopt::LD_SLSQP;
}

// Largest violation |x - c|^2 - r^2 (scaled units, ~ twice the distance outside) of an answer
// that counts as converged: about 2.5e-4 of a metre at R = 500 m.
constexpr double kHairOutside = 1e-6;

struct Problem {
  const SequenceChain* chain;
  double eps;
  bool distances;   // constraints as |x - c| - r (COBYLA) instead of |x - c|^2 - r^2
  double proximal;  // weight of (w / 2) |x - anchor|^2, as in solve_with_ipopt's polish
  const std::vector<double>* anchor;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const Problem*>(data);
  if (grad != nullptr) p->chain->gradient(x, p->eps, grad);
  double f = p->chain->objective(x, p->eps);
  if (p->proximal > 0.0) {
    for (unsigned i = 0; i < n; ++i) {
      const double d = x[i] - (*p->anchor)[i];
      f += 0.5 * p->proximal * d * d;
      if (grad != nullptr) grad[i] += p->proximal * d;
    }
  }
  return f;
}

void disk_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const Problem*>(data);
  if (p->distances) {
    p->chain->constraint_distances(x, result);
  } else {
    p->chain->constraints(x, result);
  }
  if (grad == nullptr) return;
  // Dense m x n Jacobian; each constraint touches one node's two variables.
  std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  std::vector<int> rows(2 * m);
  std::vector<int> cols(2 * m);
  std::vector<double> values(2 * m);
  p->chain->jacobian_structure(rows.data(), cols.data());
  p->chain->jacobian_values(x, values.data());
  for (unsigned k = 0; k < 2 * m; ++k) grad[static_cast<std::size_t>(rows[k]) * n + cols[k]] = values[k];
}

std::string result_name(nlopt::result r) { return nlopt_result_to_string(static_cast<nlopt_result>(r)); }

// One NLopt run from x (updated in place). Failures that still leave a point are reported
// through the status; `roundoff_limited` keeps the point, as NLopt's documentation advises.
detail::StageResult run_nlopt(const SequenceChain& chain, const std::vector<double>& x0, double eps,
                              nlopt::algorithm algorithm, const NloptSettings& s, double initial_step,
                              int max_evaluations) {
  detail::StageResult out;
  out.x = x0;
  const unsigned n = static_cast<unsigned>(chain.variable_count());
  const unsigned m = static_cast<unsigned>(chain.constraint_count());
  const double proximal = eps <= s.polish_eps ? s.polish_proximal : 0.0;
  Problem data{&chain, eps, algorithm == nlopt::LN_COBYLA, proximal, &x0};
  nlopt::opt opt(algorithm, n);
  opt.set_min_objective(objective, &data);
  if (m > 0) opt.add_inequality_mconstraint(disk_constraints, &data, std::vector<double>(m, s.constraint_tol));
  // Smoothed stages only locate the answer (as Ipopt's smoothed_tol): looser stopping tests.
  const bool smoothed = eps > s.polish_eps && algorithm != nlopt::LN_COBYLA;
  opt.set_xtol_rel(smoothed ? s.smoothed_xtol_rel : s.xtol_rel);
  opt.set_ftol_rel(smoothed ? s.smoothed_ftol_rel : s.ftol_rel);
  opt.set_maxeval(max_evaluations);
  if (initial_step > 0.0) opt.set_initial_step(initial_step);
  std::vector<double> x = x0;
  double f = 0.0;
  try {
    const nlopt::result r = opt.optimize(x, f);
    out.status = result_name(r);
    out.ok = r > 0 && r != nlopt::MAXEVAL_REACHED && r != nlopt::MAXTIME_REACHED;
  } catch (const nlopt::roundoff_limited&) {
    out.status = "ROUNDOFF_LIMITED";
    out.ok = true;  // usable when feasible: checked below and again on the returned path
  } catch (const nlopt::forced_stop&) {
    out.status = "FORCED_STOP";
  } catch (const std::invalid_argument& e) {
    out.status = std::string("INVALID_ARGS: ") + e.what();
  } catch (const std::bad_alloc&) {
    out.status = "OUT_OF_MEMORY";
  } catch (const std::runtime_error&) {
    out.status = "FAILURE";
  }
  out.iterations = opt.get_numevals();
  bool finite = true;
  for (double v : x) finite = finite && std::isfinite(v);
  if (finite) out.x = x;
  std::vector<double> g(m);
  if (m > 0) chain.constraints(out.x.data(), g.data());
  double worst = 0.0;
  for (double v : g) worst = std::max(worst, v);
  out.primal_infeasibility = worst;
  // A hair outside a disk is accepted (the returned path is clamped into the lenses and the
  // clamping reported); more is a failed run.
  out.ok = out.ok && finite && worst <= kHairOutside;
  return out;
}

bool converged(const detail::StageResult& r) {
  return r.status == "SUCCESS" || r.status == "FTOL_REACHED" || r.status == "XTOL_REACHED";
}

// Gradient methods: one run; when it stops early (SLSQP's ROUNDOFF_LIMITED is a failed line
// search, sensitive to the smallest change of the problem) two more runs, from the stage's
// start with a looser constraint tolerance and then from the better answer, keep the best.
// COBYLA: one run per initial step of `steps`, each from the previous answer while it improves.
detail::StageResult run_with_restarts(const SequenceChain& chain, const std::vector<double>& x0, double eps,
                                      nlopt::algorithm algorithm, const NloptSettings& s,
                                      const std::vector<double>& steps) {
  const bool cobyla = algorithm == nlopt::LN_COBYLA;
  const int max_evaluations = cobyla ? s.cobyla_max_evaluations : s.max_evaluations;
  detail::StageResult best = run_nlopt(chain, x0, eps, algorithm, s, steps.front(), max_evaluations);
  double best_f = chain.objective(best.x.data(), eps);
  long evaluations = best.iterations;
  auto keep_better = [&](detail::StageResult r) {
    evaluations += r.iterations;
    const double f = chain.objective(r.x.data(), eps);
    const bool better = r.ok && (!best.ok || f < best_f);
    if (better) {
      best = std::move(r);
      best_f = f;
    }
    return better;
  };
  if (cobyla) {
    for (std::size_t k = 1; k < steps.size(); ++k) {
      if (!keep_better(run_nlopt(chain, best.x, eps, algorithm, s, steps[k], max_evaluations))) break;
    }
  } else if (!converged(best)) {
    NloptSettings loose = s;
    loose.constraint_tol = s.constraint_tol * 1e3;
    keep_better(run_nlopt(chain, x0, eps, algorithm, loose, 0.0, max_evaluations));
    keep_better(run_nlopt(chain, best.x, eps, algorithm, s, 0.0, max_evaluations));
  }
  best.iterations = evaluations;
  return best;
}

}  // namespace

SequenceSolution solve_with_nlopt(const SequenceProblem& problem, const std::vector<Vec2>* warm_start,
                                  const NloptSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  const nlopt::algorithm algorithm = nlopt_algorithm(settings.algorithm);
  SequenceSolution solution;
  detail::ContinuationSettings cs;
  cs.eps_schedule = settings.eps_schedule;
  cs.merge_factors = settings.merge_factors;
  cs.polish_eps = settings.polish_eps;
  cs.max_refinements = 0;  // without multipliers a certificate is rarely tight: no refinement
  cs.gap_tolerance = 1e-9;
  const bool cobyla = settings.algorithm == NloptAlgorithm::Cobyla;
  detail::ContinuationResult r = detail::solve_by_continuation(
      problem, warm_start, cs, [&](const SequenceChain& chain, const std::vector<double>& x0, double eps, bool near) {
        // COBYLA needs initial steps: from the planner's points a coarse one, then finer.
        std::vector<double> steps = cobyla ? settings.cobyla_steps : std::vector<double>{0.0};
        if (cobyla && near && steps.size() > 1) steps.erase(steps.begin());
        return run_with_restarts(chain, x0, eps, algorithm, settings, steps);
      });
  solution = detail::to_solution(problem, std::move(r), std::string(to_string(settings.algorithm)));
  solution.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return solution;
}

}  // namespace cellfly::verify
