#include "outage_continuation.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/geometry/disk.hpp"

namespace cellfly::verify {

OutagePathCheck check_outage_path(const core::outage::OutageSequenceProblem& problem, const std::vector<Vec2>& points) {
  OutagePathCheck c;
  const std::size_t n = problem.disks.size();
  if (n == 0 || points.size() != 2 * n || points.front() != problem.start || points.back() != problem.goal) {
    c.max_violation = std::numeric_limits<double>::infinity();
    return c;
  }
  bool inside = true;
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const core::Disk& d = problem.disks[i / 2];
    inside = inside && d.contains(points[i]);
    worst = std::max(worst, d.signed_distance(points[i]));
  }
  double total = 0.0;
  bool pieces = true;
  for (std::size_t k = 1; k < n; ++k) {
    const double leg = (points[2 * k] - points[2 * k - 1]).norm();
    total += leg;
    if (std::isfinite(problem.limits.max_piece)) {
      pieces = pieces && leg <= problem.limits.max_piece * (1.0 + 1e-9);
      worst = std::max(worst, leg - problem.limits.max_piece);
    }
  }
  if (std::isfinite(problem.limits.total)) {
    pieces = pieces && total <= problem.limits.total * (1.0 + 1e-9);
    worst = std::max(worst, total - problem.limits.total);
  }
  c.feasible = inside && pieces;
  c.max_violation = std::isfinite(worst) ? worst : 0.0;
  return c;
}

namespace detail {

namespace {

// Moves every free point outside its disk (beyond the tolerance) to the disk's nearest point.
int clamp_into_disks(const core::outage::OutageSequenceProblem& problem, std::vector<Vec2>& points) {
  int moved = 0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const core::Disk& d = problem.disks[i / 2];
    if (d.contains(points[i])) continue;
    points[i] = geometry::clamp_into(d, points[i]);
    ++moved;
  }
  return moved;
}

struct Candidate {
  std::vector<Vec2> points;
  double length = std::numeric_limits<double>::infinity();
  bool feasible = false;
  double max_violation = 0.0;
  int clamped = 0;
  bool ok = false;
  std::string status;
};

Candidate candidate(const core::outage::OutageSequenceProblem& problem, const OutageChain& chain,
                    const OutageStage& stage) {
  Candidate c;
  c.points = chain.points(stage.x.data());
  c.clamped = clamp_into_disks(problem, c.points);
  const OutagePathCheck check = check_outage_path(problem, c.points);
  c.feasible = check.feasible;
  c.max_violation = check.max_violation;
  c.length = core::polyline_length(c.points);
  c.ok = stage.ok;
  c.status = stage.status;
  return c;
}

SequenceSolution from_coverage_only(const SequenceSolution& coverage) {
  SequenceSolution s = coverage;
  s.points.clear();
  if (coverage.points.empty()) return s;
  s.points.push_back(coverage.points.front());
  for (std::size_t k = 1; k + 1 < coverage.points.size(); ++k) {
    s.points.push_back(coverage.points[k]);
    s.points.push_back(coverage.points[k]);
  }
  s.points.push_back(coverage.points.back());
  s.formulation = "zero tolerance: P3(B) (" + coverage.formulation + ")";
  return s;
}

}  // namespace

SequenceSolution solve_outage_by_continuation(
    const core::outage::OutageSequenceProblem& problem, const std::vector<Vec2>* warm_start,
    const OutageNlpSettings& settings, const OutageStageSolver& solve,
    const std::function<SequenceSolution(const core::SequenceProblem&)>& coverage_only, const std::string& solver) {
  const auto t0 = std::chrono::steady_clock::now();
  if (problem.disks.empty()) throw std::invalid_argument("outage sequence problem: no disks");
  if (!problem.disks.front().contains(problem.start)) {
    throw std::invalid_argument("outage sequence problem: the start is outside the first disk");
  }
  if (problem.limits.zero()) {
    core::SequenceProblem p3{problem.start, problem.goal, problem.disks};
    return from_coverage_only(coverage_only(p3));
  }
  SequenceSolution out;
  out.solver = solver;
  if (problem.disks.size() == 1) {
    out.points = {problem.start, problem.goal};
    out.length = (problem.goal - problem.start).norm();
    const OutagePathCheck check = check_outage_path(problem, out.points);
    out.success = out.feasible = check.feasible;
    out.max_violation = check.max_violation;
    out.status = "one disk";
    out.formulation = "one disk: the segment";
    return out;
  }

  const OutageChain chain(problem);
  std::vector<double> x = chain.variables_from(warm_start);
  std::ostringstream log;
  OutageStage last;
  last.x = x;
  long iterations = 0;
  for (std::size_t s = 0; s < settings.eps_schedule.size(); ++s) {
    OutageStage r = solve(chain, x, settings.eps_schedule[s], s > 0 || warm_start != nullptr);
    iterations += r.iterations;
    log << (s ? " " : "") << "s" << r.iterations << (r.ok ? "" : "!");
    bool finite = r.x.size() == x.size();
    for (double v : r.x) finite = finite && std::isfinite(v);
    if (finite) x = r.x;
    r.x = x;
    last = std::move(r);
  }
  Candidate best = candidate(problem, chain, last);

  const double last_eps = settings.eps_schedule.empty() ? settings.polish_eps : settings.eps_schedule.back();
  const std::vector<int> groups = chain.coincident_groups(x.data(), settings.merge_factor * last_eps);
  int merged = static_cast<int>(groups.size()) - 1 - groups.back();
  if (merged > 0) {
    const OutageChain polish_chain(problem, &groups);
    const std::vector<double> x0 = polish_chain.variables_from(&best.points);
    OutageStage r = solve(polish_chain, x0, settings.polish_eps, true);
    iterations += r.iterations;
    log << " p" << r.iterations << (r.ok ? "" : "!") << " (" << merged << " merged)";
    bool finite = r.x.size() == x0.size();
    for (double v : r.x) finite = finite && std::isfinite(v);
    if (finite) {
      Candidate polished = candidate(problem, polish_chain, r);
      if (polished.ok && polished.feasible && (!best.feasible || !best.ok || polished.length < best.length)) {
        best = std::move(polished);
        log << " kept";
      }
    }
  }
  out.points = std::move(best.points);
  out.length = best.length;
  out.feasible = best.feasible;
  out.max_violation = best.max_violation;
  out.clamped_points = best.clamped;
  out.success = best.ok && best.feasible;
  out.status = best.status;
  out.iterations = iterations;
  out.formulation = "smoothed " + log.str();
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace detail
}  // namespace cellfly::verify
