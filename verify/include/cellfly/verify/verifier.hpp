#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "cellfly/core/paper/sequence_search.hpp"
#include "cellfly/core/plan_result.hpp"
#include "cellfly/geometry/certificates.hpp"
#include "cellfly/verify/sequence_solution.hpp"

namespace cellfly::verify {

/// An exact per-sequence solver: P3(B) (and the planner's handover points as a warm start,
/// u_1..u_{N-1}) in, its optimum out.
using SequenceSolver = std::function<SequenceSolution(const SequenceProblem&, const std::vector<Vec2>& warm)>;

struct NamedSolver {
  std::string name;
  SequenceSolver solve;
};

/// The exact solvers the layer cross-checks: the bend-point graph of core::sequence_exact
/// always, Ipopt and NLopt where they are built in. The first is the reference.
std::vector<NamedSolver> default_solvers();

struct VerifyOptions {
  std::size_t max_sequences = 0;       ///< verify the best K evaluated sequences; 0: all of them
  double agreement_tolerance = 1e-7;   ///< check: solvers agree on the length to this (relative)
  double optimality_tolerance = 1e-9;  ///< proved bracket (upper - lower) within this of upper: optimal
  geometry::CertificateTolerance certificate_tolerance;
};

/// What is proved about one sequence's path. Only the exact feasibility decision and the
/// rigorous bracket [lower_bound, upper_bound] enter it; the numerical checks never do.
enum class SequenceVerdict {
  OptimalForSequence,  ///< feasible (exact), and upper_bound - lower_bound <= tolerance * upper_bound
  Suboptimal,          ///< a feasible reference path is proved shorter by more than the tolerance
  Unproved,            ///< feasible, but the bracket does not close and no shorter path is proved
  InfeasiblePath,      ///< the path fails the exact feasibility decision
};
std::string_view to_string(SequenceVerdict verdict);

struct SequenceVerification {
  std::vector<int> sequence;
  double planner_length = 0.0;  ///< the verified path's length (double arithmetic)
  long planner_iterations = 0;
  bool planner_converged = true;
  std::vector<Vec2> planner_points;
  std::vector<SequenceSolution> solutions;  ///< one per solver, in default_solvers() order
  double optimum = 0.0;                     ///< the reference solver's length (numerical)

  // -- exact: decided on the doubles (CGAL), no tolerance
  bool feasible = false;          ///< the endpoints are the problem's and every leg lies in its closed disk
  bool optimum_feasible = false;  ///< the same decision on the reference solver's path (moved inside by ulps)
  double max_violation_m = 0.0;   ///< rigorous upper bound on how far points lie outside their disks (0 if feasible)

  // -- rigorous: directed rounding
  std::vector<Vec2> dual;      ///< y_1..y_N certifying lower_bound
  double lower_bound = 0.0;    ///< LB(dual / max(1, max |y_n|)) rounded down: <= the optimum
  double upper_bound = 0.0;    ///< the verified path's length rounded up
  double certified_gap = 0.0;  ///< upper_bound - lower_bound, rounded up (>= 0)
  double relative_gap = 0.0;   ///< certified_gap / upper_bound
  double optimum_upper = 0.0;  ///< the reference path's length rounded up

  // -- numerical checks (tolerances in options)
  double solver_spread = 0.0;                     ///< largest relative difference between solvers
  bool solvers_agree = true;                      ///< solver_spread <= agreement_tolerance
  bool within_tolerance = false;                  ///< endpoints, regions and legs pass within the position tolerance
  geometry::PathCertificate planner_certificate;  ///< on the verified path (Proposition 1, KKT checks)
  geometry::PathCertificate optimum_certificate;  ///< on the reference optimum's path
  SequenceVerdict verdict = SequenceVerdict::Unproved;
};

struct VerificationReport {
  std::string method = "paper";                 ///< whose path is verified
  core::PlanResult plan;                        ///< that method's answer
  std::vector<SequenceVerification> sequences;  ///< the method's own sequence first
  std::string verdict;                          ///< of the chosen sequence (sequences.front())
  /// Rigorous, paper method only, when every evaluated sequence was verified: min(the branch
  /// and bound's pruned prefix bounds, every verified sequence's lower_bound), a lower bound on
  /// the length of every path through any association sequence. NaN when not available.
  double global_lower_bound = std::numeric_limits<double>::quiet_NaN();
  /// The chosen path is feasible and its upper_bound is within the optimality tolerance of
  /// global_lower_bound: optimal over all sequences, proved.
  bool optimal_over_all_sequences = false;
  double wall_time_s = 0.0;
};

/// Verifies one sequence: every solver, the dual bound, the certificates on both paths.
SequenceVerification verify_sequence(const SequenceProblem& problem, const std::vector<int>& sequence,
                                     const core::paper::AlternatingResult& planner,
                                     const std::vector<NamedSolver>& solvers, const VerifyOptions& options);

/// Runs the paper planner on the scenario, then verifies the sequences it evaluated.
VerificationReport verify_scenario(const core::Scenario& scenario,
                                   const core::paper::SequenceSearchOptions& search = {},
                                   const VerifyOptions& options = {});

/// Whether a method's answer can be verified: a feasible plan in association form (a
/// sequence of N stations and N + 1 waypoints). Infeasible plans are reported as such.
bool verifiable(const core::PlanResult& plan);

/// Verifies another method's answer: its own sequence and path, nothing else. Throws
/// std::invalid_argument when the plan is feasible but not verifiable.
VerificationReport verify_plan(const core::Scenario& scenario, const core::PlanResult& plan,
                               const VerifyOptions& options = {});

}  // namespace cellfly::verify
