#include "cellfly/geometry/circle_intersection.hpp"

#include <algorithm>
#include <cmath>

namespace cellfly::geometry {

namespace {

// A double-double number hi + lo (error-free transformations), enough to take the difference
// of two nearly equal squares without the cancellation of plain doubles.
struct Wide {
  double hi = 0.0;
  double lo = 0.0;
};

Wide two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

Wide add(const Wide& x, const Wide& y) {
  const Wide s = two_sum(x.hi, y.hi);
  return two_sum(s.hi, s.lo + x.lo + y.lo);
}

Wide negate(const Wide& x) { return {-x.hi, -x.lo}; }

Wide square(const Wide& x) {
  const double p = x.hi * x.hi;
  const double e = std::fma(x.hi, x.hi, -p);
  return two_sum(p, e + 2.0 * x.hi * x.lo);
}

double value(const Wide& x) { return x.hi + x.lo; }

}  // namespace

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
  const Vec2 left(-dir.y(), dir.x());
  // A thick lens: (ra + rb)^2 - d^2 and d^2 - (ra - rb)^2 in plain doubles are each above 2^40
  // times a bound on their rounding (of the squares, and of d through the rounded centre
  // difference, up to an ulp of the coordinates), so h from their product (Heron) is accurate
  // to about 1e-12 relative; the circles cross.
  {
    const double sum = ra + rb;
    const double d2 = delta.squaredNorm();
    const double outer = sum * sum - d2;
    const double inner = d2 - (ra - rb) * (ra - rb);
    const double coordinates =
        std::max({std::abs(a.center.x()), std::abs(a.center.y()), std::abs(b.center.x()), std::abs(b.center.y())});
    const double rounding = 0x1p-52 * (sum * sum + 4.0 * d2 + 4.0 * d * coordinates);
    if (outer > 0x1p40 * rounding && inner > 0x1p40 * rounding) {
      const double h = std::sqrt(outer * inner) / (2.0 * d);
      const Vec2 foot = a.center + dir * ((d2 + (ra - rb) * sum) / (2.0 * d));
      out.relation = CircleRelation::Crossing;
      out.count = 2;
      out.points[0] = foot + left * h;
      out.points[1] = foot - left * h;
      return out;
    }
  }
  // (ra + rb)^2 - d^2 and d^2 - (ra - rb)^2, each nearly exact (the centre differences and the
  // radii sums in double-double): their signs tell crossing from tangent, and their product is
  // 4 d^2 h^2 (Heron), so a lens thinner than the tolerance keeps its true half-height h.
  const Wide dx = two_sum(b.center.x(), -a.center.x());
  const Wide dy = two_sum(b.center.y(), -a.center.y());
  const Wide d2 = add(square(dx), square(dy));
  const double outer = value(add(square(two_sum(ra, rb)), negate(d2)));
  const double inner = value(add(d2, negate(square(two_sum(ra, -rb)))));
  const double scale = std::max(
      {std::abs(a.center.x()), std::abs(a.center.y()), std::abs(b.center.x()), std::abs(b.center.y()), ra, rb});
  const double h = outer > 0.0 && inner > 0.0 ? std::sqrt(outer * inner) / (2.0 * d) : 0.0;
  // A lens whose two corners round to nearly the same double is taken as its touching point.
  const bool resolvable = h > 16.0 * 0x1p-52 * scale;
  if (!resolvable && outer <= inner) {
    out.relation = CircleRelation::ExternalTangent;
    out.count = 1;
    // The point dividing the centres in the ratio ra : rb (the touching point; within a gap,
    // a point of the gap): one rounding per coordinate, none where the point is a double.
    out.points[0] = (rb * a.center + ra * b.center) / (ra + rb);
    return out;
  }
  if (!resolvable) {
    out.relation = CircleRelation::InternalTangent;
    out.count = 1;
    // The touching point lies beyond the smaller disk, on the side away from the larger centre:
    // the external division of the centres in the ratio of the radii (as a double where it is
    // one); nested within the slack, or radii within it of each other, the construction along
    // dir (the division would land off the circles by ra (|ra - rb| - d) / |ra - rb|).
    const double dr = ra - rb;
    if (inner >= 0.0 && std::abs(dr) > tol) {  // touching exactly (not nested within the slack)
      out.points[0] = (ra * b.center - rb * a.center) / dr;
    } else {
      out.points[0] = ra >= rb ? a.center + dir * (0.5 * (ra + d + rb)) : a.center + dir * (0.5 * (d - rb - ra));
    }
    return out;
  }
  const double x = (value(d2) + (ra - rb) * (ra + rb)) / (2.0 * d);
  const Vec2 foot = a.center + dir * x;
  out.relation = CircleRelation::Crossing;
  out.count = 2;
  out.points[0] = foot + left * h;
  out.points[1] = foot - left * h;
  return out;
}

}  // namespace cellfly::geometry
