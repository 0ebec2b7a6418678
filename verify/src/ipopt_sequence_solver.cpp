#include "cellfly/verify/ipopt_sequence_solver.hpp"

#include <chrono>
#include <cstdlib>
#include <string>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "sequence_tnlp.hpp"
#include "smoothing_continuation.hpp"

namespace cellfly::verify {

namespace {

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Status";
}

bool usable(Ipopt::ApplicationReturnStatus s) {
  return s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level;
}

class IpoptStages {
 public:
  explicit IpoptStages(const IpoptSettings& settings) : settings_(settings), app_(IpoptApplicationFactory()) {
    Ipopt::OptionsList& o = *app_->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
    o.SetNumericValue("tol", settings.tol);
    o.SetNumericValue("constr_viol_tol", settings.tol);
    o.SetNumericValue("dual_inf_tol", settings.tol);
    o.SetNumericValue("compl_inf_tol", settings.tol);
    o.SetIntegerValue("max_iter", settings.max_iterations);
    o.SetStringValue("hessian_approximation", "exact");
    o.SetStringValue("mu_strategy", settings.mu_strategy);
    // No relaxation of the disk constraints: the answer must lie in the closed lenses.
    o.SetNumericValue("bound_relax_factor", 0.0);
    // MUMPS reserves 1000% extra workspace by default: on these tiny systems allocating it is
    // half the solve time. Ipopt grows the workspace and refactorises if it is ever short.
    o.SetIntegerValue("mumps_mem_percent", 5);
    initialised_ = app_->Initialize(std::getenv("CELLFLY_IPOPT_OPT") ? std::getenv("CELLFLY_IPOPT_OPT") : "") ==
                   Ipopt::Solve_Succeeded;
  }

  detail::StageResult operator()(const SequenceChain& chain, const std::vector<double>& x0, double eps,
                                 bool near_optimal) {
    detail::StageResult out;
    out.x = x0;
    if (!initialised_) {
      out.status = "Ipopt_Initialize_Failed";
      return out;
    }
    // From a previous stage's answer: a small barrier, and slacks not pushed off the boundary.
    Ipopt::OptionsList& o = *app_->Options();
    const bool polish = eps <= settings_.polish_eps;
    const double tol = polish ? settings_.tol : settings_.smoothed_tol;
    o.SetIntegerValue("max_iter", polish ? settings_.max_polish_iterations : settings_.max_iterations);
    o.SetNumericValue("tol", tol);
    o.SetNumericValue("dual_inf_tol", tol);
    o.SetNumericValue("compl_inf_tol", tol);
    o.SetNumericValue("mu_init", near_optimal ? settings_.warm_start_mu : 0.1);
    o.SetStringValue("mu_strategy", near_optimal ? settings_.warm_mu_strategy : settings_.mu_strategy);
    o.SetNumericValue("slack_bound_push", near_optimal ? 1e-8 : 1e-2);
    o.SetNumericValue("slack_bound_frac", near_optimal ? 1e-8 : 1e-2);
    Ipopt::SmartPtr<detail::SequenceTnlp> nlp =
        new detail::SequenceTnlp(chain, x0, eps, polish ? settings_.polish_proximal : 0.0);
    const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
    if (!nlp->solution().empty()) out.x = nlp->solution();
    out.multipliers = nlp->constraint_multipliers();
    out.status = status_name(status);
    out.ok = usable(status);
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics(); Ipopt::IsValid(stats)) {
      out.iterations = stats->IterationCount();
      double dual_inf = 0.0;
      double constr_viol = 0.0;
      double complementarity = 0.0;
      double kkt = 0.0;
      stats->Infeasibilities(dual_inf, constr_viol, complementarity, kkt);
      out.primal_infeasibility = constr_viol;
      out.dual_infeasibility = dual_inf;
    }
    return out;
  }

 private:
  const IpoptSettings& settings_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  bool initialised_ = false;
};

}  // namespace

SequenceSolution solve_with_ipopt(const SequenceProblem& problem, const std::vector<Vec2>* warm_start,
                                  const IpoptSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  detail::ContinuationSettings cs;
  cs.eps_schedule = settings.eps_schedule;
  cs.merge_factors = settings.merge_factors;
  cs.refine_factor = settings.refine_factor;
  cs.polish_eps = settings.polish_eps;
  cs.max_refinements = settings.max_refinements;
  cs.gap_tolerance = settings.gap_tolerance;
  IpoptStages stages(settings);
  detail::ContinuationResult r =
      detail::solve_by_continuation(problem, warm_start, cs,
                                    [&](const SequenceChain& chain, const std::vector<double>& x0, double eps,
                                        bool near_optimal) { return stages(chain, x0, eps, near_optimal); });
  SequenceSolution s = detail::to_solution(problem, std::move(r), "ipopt");
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace cellfly::verify
