#include "cellfly/geometry/circle_intersection.hpp"

#include <algorithm>
#include <cmath>

namespace cellfly::geometry {

CircleIntersection intersect_circles(const Disk& a, const Disk& b) {
  CircleIntersection out;
  const Vec2 delta = b.center - a.center;
  const double d = delta.norm();
  const double ra = a.radius;
  const double rb = b.radius;
  const double tol = slack(ra) + slack(rb);

  if (d <= tol && std::abs(ra - rb) <= tol) {
    out.relation = CircleRelation::Coincident;
    return out;
  }
  if (d > ra + rb + tol) {
    out.relation = CircleRelation::Separate;
    return out;
  }
  if (d < std::abs(ra - rb) - tol) {
    out.relation = CircleRelation::Nested;
    return out;
  }
  const Vec2 dir = delta / d;
  if (d >= ra + rb - tol) {
    out.relation = CircleRelation::ExternalTangent;
    out.count = 1;
    out.points[0] = a.center + dir * (ra + 0.5 * (d - ra - rb));
    return out;
  }
  if (d <= std::abs(ra - rb) + tol) {
    out.relation = CircleRelation::InternalTangent;
    out.count = 1;
    // The touching point lies beyond the smaller disk, on the side away from the larger centre.
    out.points[0] = ra >= rb ? a.center + dir * (0.5 * (ra + d + rb))
                             : a.center + dir * (0.5 * (d - rb - ra));
    return out;
  }
  const double x = (d * d + ra * ra - rb * rb) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, ra * ra - x * x));
  const Vec2 foot = a.center + dir * x;
  const Vec2 left(-dir.y(), dir.x());
  out.relation = CircleRelation::Crossing;
  out.count = 2;
  out.points[0] = foot + left * h;
  out.points[1] = foot - left * h;
  return out;
}

}  // namespace cellfly::geometry
