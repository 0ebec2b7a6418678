#pragma once

#include <functional>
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
  std::size_t max_sequences = 0;     ///< verify the best K evaluated sequences; 0: all of them
  double agreement_tolerance = 1e-7; ///< solvers must agree on the length to this (relative)
  double optimality_tolerance = 1e-9;///< planner within this of the optimum: optimal for its sequence
  geometry::CertificateTolerance certificate_tolerance;
};

enum class SequenceVerdict {
  CertifiedOptimal,    ///< planner length - lower bound within the optimality tolerance
  Suboptimal,          ///< the planner's path is longer than the proved optimum for its sequence
  SolverDisagreement,  ///< the exact solvers disagree beyond the agreement tolerance
};
std::string_view to_string(SequenceVerdict verdict);

struct SequenceVerification {
  std::vector<int> sequence;
  double planner_length = 0.0;
  long planner_iterations = 0;
  bool planner_converged = true;
  std::vector<Vec2> planner_points;
  std::vector<SequenceSolution> solutions;  ///< one per solver, in default_solvers() order
  double optimum = 0.0;                     ///< the reference solver's length
  double lower_bound = 0.0;                 ///< best proved dual bound (math.md section 5)
  double certified_gap = 0.0;               ///< planner_length - lower_bound, metres
  double relative_gap = 0.0;                ///< certified_gap / planner_length
  double solver_spread = 0.0;               ///< largest relative difference between solvers
  geometry::PathCertificate planner_certificate;  ///< on the planner's path
  geometry::PathCertificate optimum_certificate;  ///< on the reference optimum's path
  SequenceVerdict verdict = SequenceVerdict::CertifiedOptimal;
};

struct VerificationReport {
  core::PlanResult plan;                      ///< the paper planner's answer
  std::vector<SequenceVerification> sequences;///< best planner length first
  std::string verdict;                        ///< of the chosen sequence (sequences.front())
  double wall_time_s = 0.0;
};

/// Verifies one sequence: every solver, the dual bound, the certificates on both paths.
SequenceVerification verify_sequence(const SequenceProblem& problem, const std::vector<int>& sequence,
                                     const core::paper::AlternatingResult& planner,
                                     const std::vector<NamedSolver>& solvers, const VerifyOptions& options);

/// Runs the paper planner on the scenario, then verifies the sequences it evaluated.
VerificationReport verify_scenario(const core::Scenario& scenario, const core::paper::SequenceSearchOptions& search = {},
                                   const VerifyOptions& options = {});

}  // namespace cellfly::verify
