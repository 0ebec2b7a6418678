#include "cellfly/core/path_result.hpp"

#include <algorithm>
#include <cmath>

#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/geometry/circle_intersection.hpp"
#include "cellfly/geometry/exact_coverage.hpp"
#include "cellfly/geometry/lens.hpp"
#include "cellfly/geometry/tolerance.hpp"

namespace cellfly::core {

std::vector<HandoverKind> classify_handovers(const std::vector<Vec2>& points) {
  std::vector<HandoverKind> kinds;
  if (points.size() < 3) return kinds;
  kinds.reserve(points.size() - 2);
  for (std::size_t n = 1; n + 1 < points.size(); ++n) {
    const double a = (points[n] - points[n - 1]).norm();
    const double b = (points[n + 1] - points[n]).norm();
    const double chord = (points[n + 1] - points[n - 1]).norm();
    const double detour = a + b - chord;
    kinds.push_back(detour <= 1e-9 * (a + b) + 1e-12 ? HandoverKind::NonTurning : HandoverKind::Turning);
  }
  return kinds;
}

void fill_path(PlanResult& result, const Scenario& scenario, const std::vector<int>& sequence,
               const std::vector<Vec2>& points) {
  result.status = PlanStatus::Planned;
  result.sequence = sequence;
  result.waypoints = points;
  if (!scenario.stations.empty()) (void)nudge_into_serving_disks(result.waypoints, sequence, scenario.disks());
  result.length = polyline_length(result.waypoints);
  result.time = result.length / scenario.uav.speed;
  result.handovers.clear();
  const std::vector<HandoverKind> kinds = classify_handovers(result.waypoints);
  for (std::size_t n = 0; n + 1 < sequence.size() && n < kinds.size(); ++n) {
    result.handovers.push_back({result.waypoints[n + 1], sequence[n], sequence[n + 1], kinds[n]});
  }
}

namespace {

// Whether p lies inside disk d by a margin that double arithmetic cannot get wrong: the
// computed |p - c|^2 - r^2 is within 8 eps (|p - c|^2 + r^2) of the exact value, far below
// the 1e-13 used here. False says nothing.
bool clearly_inside(const Vec2& p, const Disk& d) {
  const double dx = p.x() - d.center.x();
  const double dy = p.y() - d.center.y();
  const double q = dx * dx + dy * dy;
  const double r2 = d.radius * d.radius;
  return q - r2 < -1e-13 * (q + r2);
}

// Pulls p radially to 1 - 4e-13 of d's radius from its centre (inside by the margin of
// clearly_inside): 2e-13 of the radius further in than the circle.
Vec2 pulled_inside(const Vec2& p, const Disk& d) {
  const Vec2 offset = p - d.center;
  const double norm = offset.norm();
  if (norm == 0.0) return p;
  return d.center + offset * (d.radius * (1.0 - 4e-13) / norm);
}

}  // namespace

int nudge_into_serving_disks(std::vector<Vec2>& points, const std::vector<int>& sequence,
                             const std::vector<Disk>& disks, NudgeStep step) {
  int stuck = 0;
  for (std::size_t n = 1; n + 1 < points.size() && n < sequence.size(); ++n) {
    const Disk& a = disks[static_cast<std::size_t>(sequence[n - 1])];
    const Disk& b = disks[static_cast<std::size_t>(sequence[n])];
    Vec2& u = points[n];
    if (clearly_inside(u, a) && clearly_inside(u, b)) continue;
    const double reach = geometry::slack(std::max(a.radius, b.radius));
    // A corner (on both circles up to rounding): pulled in by 2e-13 of a radius, decided in
    // double arithmetic, where the lens is not too thin for it.
    if (step == NudgeStep::Fast) {
      Vec2 p = u;
      for (int round = 0; round < 3; ++round) {
        if (!clearly_inside(p, a)) p = pulled_inside(p, a);
        if (!clearly_inside(p, b)) p = pulled_inside(p, b);
      }
      if (clearly_inside(p, a) && clearly_inside(p, b) && (p - u).norm() <= reach) {
        u = p;
        continue;
      }
    }
    auto inside_both = [&](const Vec2& p) {
      return geometry::in_closed_disk_exactly(p, a) && geometry::in_closed_disk_exactly(p, b);
    };
    if (inside_both(u)) continue;
    // Tangent disks share one point: their touching point, where it is a double.
    const geometry::CircleIntersection touch = geometry::intersect_circles(a, b);
    if (touch.count == 1 && (touch.points[0] - u).norm() <= reach && inside_both(touch.points[0])) {
      u = touch.points[0];
      continue;
    }
    // Alternating radial pulls into whichever disk excludes it (convex sets: the pulls converge
    // on the intersection), to a margin inside the circle of one ulp of the coordinates,
    // doubled each round.
    // (Fast skips them: at the tip of a thin lens they zigzag in the wedge for all their
    // rounds, and the walk below places the point in a few exact tests.)
    Vec2 pulled = u;
    const double ulp = std::ldexp(std::max({std::abs(u.x()), std::abs(u.y()), a.radius, b.radius}), -52);
    for (int round = 0; step == NudgeStep::Least && round < 16 && !inside_both(pulled); ++round) {
      for (const Disk* d : {&a, &b}) {
        if (geometry::in_closed_disk_exactly(pulled, *d)) continue;
        const Vec2 offset = pulled - d->center;
        const double want = std::max(0.0, d->radius - std::ldexp(ulp, round));
        pulled = d->center + offset * (want / offset.norm());
      }
    }
    // A move of rounding's size only (reach): a point further out is a defect for the caller's
    // checks to find, not to hide.
    if (step == NudgeStep::Least && inside_both(pulled) && (pulled - u).norm() <= reach) {
      u = pulled;
      continue;
    }
    const geometry::Lens::CentreLineEnds ends = geometry::Lens{a, b}.centre_line_ends(Vec2(1.0, 0.0));
    const Vec2 target = 0.5 * (ends.on_a + ends.on_b);
    bool placed = false;
    for (int k = -52; k <= -16 && !placed; ++k) {
      const Vec2 moved = u + std::ldexp(1.0, k) * (target - u);
      if ((moved - u).norm() > reach) break;
      if (inside_both(moved)) {
        u = moved;
        placed = true;
      }
    }
    stuck += placed ? 0 : 1;
  }
  return stuck;
}

PlanResult infeasible_result(PlanStatus status, const std::string& method) {
  PlanResult r;
  r.status = status;
  r.method = method;
  return r;
}

}  // namespace cellfly::core
