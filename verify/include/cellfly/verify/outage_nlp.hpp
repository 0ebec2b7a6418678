#pragma once

#include <vector>

#include "cellfly/core/outage/outage_problem.hpp"
#include "cellfly/verify/sequence_solution.hpp"

namespace cellfly::verify {

/// How the cross-check solvers of the outage sequence problem PO(B) (docs/math.md section 11)
/// proceed (docs/outage.md, "Verification"). Every leg is smoothed to sqrt(|d|^2 + eps^2)
/// (scaled units, the largest radius of the sequence), eps driven down `eps_schedule` over
/// warm-started solves; the total limit uses the smoothed outage legs, which over-estimate the
/// true ones, so its answer meets the true total. A final polish merges the points of legs
/// shorter than merge_factor * (last eps) into one variable and solves with polish_eps. The
/// better feasible answer of the last smoothed stage and the polish is returned.
struct OutageNlpSettings {
  std::vector<double> eps_schedule{1e-2, 1e-4, 1e-6, 1e-8, 1e-10};
  double merge_factor = 100.0;
  double polish_eps = 1e-12;
  double tol = 1e-11;  ///< Ipopt's tol; NLopt's xtol_rel
  int max_iterations = 400;
};

/// Whether x_0..x_M meets PO(B): the problem's start and goal, every point in its disk (with
/// the disks' tolerance), every outage leg at most max_piece and all together at most total,
/// each limit with a relative slack of 1e-9 (a check). `max_violation` (metres): the largest
/// excess over a disk or a limit (<= 0 when all are met).
struct OutagePathCheck {
  bool feasible = false;
  double max_violation = 0.0;
};
OutagePathCheck check_outage_path(const core::outage::OutageSequenceProblem& problem, const std::vector<Vec2>& points);

/// PO(B) by Ipopt (exact derivatives of the smoothed problem). `warm_start` is x_0..x_M or
/// null. With a zero limit the problem is P3(B) and solve_with_ipopt solves it (u_k = v_k).
/// The answer's points are clamped into their disks; `length` is their polyline length and
/// `points` are x_0..x_M. Throws std::invalid_argument for an empty sequence or a start
/// outside the first disk.
SequenceSolution solve_outage_with_ipopt(const core::outage::OutageSequenceProblem& problem,
                                         const std::vector<Vec2>* warm_start = nullptr,
                                         const OutageNlpSettings& settings = {});

/// The same by NLopt's SLSQP (gradients; with a zero limit solve_with_nlopt).
SequenceSolution solve_outage_with_nlopt(const core::outage::OutageSequenceProblem& problem,
                                         const std::vector<Vec2>* warm_start = nullptr,
                                         const OutageNlpSettings& settings = {});

}  // namespace cellfly::verify
