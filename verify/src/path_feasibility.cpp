#include "cellfly/verify/path_feasibility.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace cellfly::verify {

FeasibilityCheck check_feasibility(const SequenceProblem& problem, const std::vector<Vec2>& points) {
  const std::size_t n_disks = problem.disks.size();
  if (points.size() != n_disks + 1) {
    throw std::invalid_argument("check_feasibility: a path for N disks has N+1 points");
  }
  FeasibilityCheck out;
  out.endpoints_ok = points.front() == problem.start && points.back() == problem.goal;
  bool inside = problem.disks.front().contains(points.front()) && problem.disks.back().contains(points.back());
  out.max_violation = -std::numeric_limits<double>::infinity();
  for (std::size_t n = 1; n < n_disks; ++n) {
    for (const core::Disk* d : {&problem.disks[n - 1], &problem.disks[n]}) {
      const double v = d->signed_distance(points[n]);
      if (v > out.max_violation) {
        out.max_violation = v;
        out.worst_point = static_cast<int>(n);
      }
      inside = inside && d->contains(points[n]);
    }
  }
  if (n_disks == 1) out.max_violation = 0.0;
  out.feasible = inside && out.endpoints_ok;
  return out;
}

Vec2 project_onto_lens(const geometry::Lens& lens, const Vec2& p) {
  if (lens.contains(p)) return p;
  const Vec2 on_a = geometry::clamp_into(lens.a, p);
  if (lens.b.contains(on_a)) return on_a;
  const Vec2 on_b = geometry::clamp_into(lens.b, p);
  if (lens.a.contains(on_b)) return on_b;
  // Neither disk's projection lies in the other: the nearest point is a corner.
  const geometry::CircleIntersection c = lens.corners();
  if (c.count == 0) return on_a;  // empty lens: no answer; nested disks never get here
  if (c.count == 1) return c.points[0];
  return (c.points[0] - p).squaredNorm() <= (c.points[1] - p).squaredNorm() ? c.points[0] : c.points[1];
}

int clamp_into_lenses(const SequenceProblem& problem, std::vector<Vec2>& points) {
  int moved = 0;
  for (std::size_t n = 1; n + 1 < points.size() && n < problem.disks.size(); ++n) {
    const geometry::Lens lens{problem.disks[n - 1], problem.disks[n]};
    if (lens.contains(points[n])) continue;
    points[n] = project_onto_lens(lens, points[n]);
    ++moved;
  }
  return moved;
}

}  // namespace cellfly::verify
