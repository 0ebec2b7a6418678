#include <cmath>
#include <string>
#include <vector>

#include <nlopt.hpp>

#include "cellfly/verify/nlopt_sequence_solver.hpp"
#include "cellfly/verify/outage_nlp.hpp"
#include "outage_continuation.hpp"

namespace cellfly::verify {

namespace {

struct OutageNloptData {
  const detail::OutageChain* chain;
  double eps;
};

double outage_objective(unsigned, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const OutageNloptData*>(data);
  if (grad != nullptr) p->chain->gradient(x, p->eps, grad);
  return p->chain->objective(x, p->eps);
}

void outage_constraints(unsigned, double* result, unsigned, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const OutageNloptData*>(data);
  p->chain->constraints(x, p->eps, result);
  if (grad != nullptr) p->chain->jacobian(x, p->eps, grad);  // NLopt's layout: row-major m x n
}

detail::OutageStage run_slsqp(const detail::OutageChain& chain, const std::vector<double>& x0, double eps,
                              const OutageNlpSettings& settings) {
  detail::OutageStage out;
  out.x = x0;
  const unsigned n = static_cast<unsigned>(chain.variable_count());
  const unsigned m = static_cast<unsigned>(chain.constraint_count());
  OutageNloptData data{&chain, eps};
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  opt.set_min_objective(outage_objective, &data);
  if (m > 0) opt.add_inequality_mconstraint(outage_constraints, &data, std::vector<double>(m, 1e-13));
  opt.set_xtol_rel(settings.tol);
  opt.set_ftol_rel(1e-15);
  opt.set_maxeval(20 * settings.max_iterations);
  std::vector<double> x = x0;
  double f = 0.0;
  try {
    const nlopt::result r = opt.optimize(x, f);
    out.status = nlopt_result_to_string(static_cast<nlopt_result>(r));
    out.ok = r > 0 && r != nlopt::MAXEVAL_REACHED && r != nlopt::MAXTIME_REACHED;
  } catch (const nlopt::roundoff_limited&) {
    out.status = "ROUNDOFF_LIMITED";
    out.ok = true;  // its point is used when it is feasible (checked by the caller)
  } catch (const std::exception& e) {
    out.status = std::string("FAILURE: ") + e.what();
  }
  out.iterations = opt.get_numevals();
  bool finite = true;
  for (double v : x) finite = finite && std::isfinite(v);
  if (finite) out.x = x;
  out.ok = out.ok && finite;
  return out;
}

}  // namespace

SequenceSolution solve_outage_with_nlopt(const core::outage::OutageSequenceProblem& problem,
                                         const std::vector<Vec2>* warm_start, const OutageNlpSettings& settings) {
  return detail::solve_outage_by_continuation(
      problem, warm_start, settings,
      [&](const detail::OutageChain& chain, const std::vector<double>& x0, double eps, bool) {
        return run_slsqp(chain, x0, eps, settings);
      },
      [](const core::SequenceProblem& p3) { return solve_with_nlopt(p3); }, "nlopt-slsqp");
}

}  // namespace cellfly::verify
