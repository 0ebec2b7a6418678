#include <string>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "cellfly/verify/ipopt_sequence_solver.hpp"
#include "cellfly/verify/outage_nlp.hpp"
#include "outage_continuation.hpp"
#include "outage_tnlp.hpp"

namespace cellfly::verify {

namespace {

std::string outage_status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    default: return "Ipopt_Status_" + std::to_string(static_cast<int>(s));
  }
}

class IpoptOutageStages {
 public:
  explicit IpoptOutageStages(const OutageNlpSettings& settings) : settings_(settings), app_(IpoptApplicationFactory()) {
    Ipopt::OptionsList& o = *app_->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
    o.SetIntegerValue("max_iter", settings.max_iterations);
    o.SetStringValue("hessian_approximation", "exact");
    o.SetNumericValue("bound_relax_factor", 0.0);  // the answer must lie in the closed disks
    o.SetNumericValue("constr_viol_tol", 1e-12);
    o.SetIntegerValue("mumps_mem_percent", 5);
    initialised_ = app_->Initialize("") == Ipopt::Solve_Succeeded;
  }

  detail::OutageStage operator()(const detail::OutageChain& chain, const std::vector<double>& x0, double eps,
                                 bool near_optimal) {
    detail::OutageStage out;
    out.x = x0;
    if (!initialised_) {
      out.status = "Ipopt_Initialize_Failed";
      return out;
    }
    Ipopt::OptionsList& o = *app_->Options();
    const double tol = near_optimal ? settings_.tol : 1e-6;
    o.SetNumericValue("tol", tol);
    o.SetNumericValue("dual_inf_tol", tol);
    o.SetNumericValue("compl_inf_tol", tol);
    o.SetNumericValue("mu_init", near_optimal ? 1e-9 : 0.1);
    o.SetStringValue("mu_strategy", near_optimal ? "monotone" : "adaptive");
    o.SetNumericValue("slack_bound_push", near_optimal ? 1e-10 : 1e-2);
    o.SetNumericValue("slack_bound_frac", near_optimal ? 1e-10 : 1e-2);
    Ipopt::SmartPtr<detail::OutageTnlp> nlp = new detail::OutageTnlp(chain, x0, eps);
    const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
    if (nlp->solution().size() == x0.size()) out.x = nlp->solution();
    out.status = outage_status_name(status);
    out.ok = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics(); Ipopt::IsValid(stats)) {
      out.iterations = stats->IterationCount();
    }
    return out;
  }

 private:
  const OutageNlpSettings& settings_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  bool initialised_ = false;
};

}  // namespace

SequenceSolution solve_outage_with_ipopt(const core::outage::OutageSequenceProblem& problem,
                                         const std::vector<Vec2>* warm_start, const OutageNlpSettings& settings) {
  IpoptOutageStages stages(settings);
  return detail::solve_outage_by_continuation(
      problem, warm_start, settings,
      [&](const detail::OutageChain& chain, const std::vector<double>& x0, double eps, bool near) {
        return stages(chain, x0, eps, near);
      },
      [](const core::SequenceProblem& p3) { return solve_with_ipopt(p3); }, "ipopt");
}

}  // namespace cellfly::verify
