// One of the certificates' translation units that include CGAL (exact_coverage.cpp,
// length_bounds.cpp and dual_bound.cpp are the others). Every quantity is written once, generic
// in the number type NT, and evaluated first with CGAL's interval arithmetic (rounding towards
// +inf under Protect_FPU_rounding). Where an interval comparison cannot decide a branch, both
// branches are evaluated and their hull kept, so the interval pass encloses the exact value and
// only a final verdict can be undecided: that raises Uncertain_conversion_exception and the
// verdict is evaluated again with an exact number type, CGAL::Mpzf for polynomial predicates
// (sums and products of the input doubles) and CORE::Expr where square roots enter. A double is
// a rational, so every verdict is the exact one on the given coordinates.

#include "exact_kernel.hpp"

#include <CGAL/CORE_Expr.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>
#include <CGAL/Uncertain.h>

#include <algorithm>
#include <limits>

namespace cellfly::geometry::exact {
namespace {

using Interval = CGAL::Interval_nt_advanced;  // correct only while the rounding mode is upward
using Real = CORE::Expr;                      // exact with square roots
using Polynomial = CGAL::Mpzf;                // exact for +, -, * on doubles

constexpr double kInf = std::numeric_limits<double>::infinity();

// fn(Interval) under upward rounding; if it throws (a verdict the intervals cannot decide),
// fn(Exact) with the rounding mode restored.
template <class Exact, class Fn>
auto filtered(const Fn& fn) -> decltype(fn(Exact{})) {
  {
    CGAL::Protect_FPU_rounding<true> upward;
    try {
      return fn(Interval{});
    } catch (const CGAL::Uncertain_conversion_exception&) {
      // undecided: fall through to the exact evaluation
    }
  }
  return fn(Exact{});
}

// ---- branching that the interval pass survives ----------------------------------------------

template <class NT>
struct P {
  NT x;
  NT y;
};

inline Interval hull(const Interval& a, const Interval& b) {
  return {std::min(a.inf(), b.inf()), std::max(a.sup(), b.sup())};
}
inline P<Interval> hull(const P<Interval>& a, const P<Interval>& b) { return {hull(a.x, b.x), hull(a.y, b.y)}; }

// cond ? then() : otherwise(); for intervals an undecided cond gives the hull of both.
template <class Then, class Else>
auto when(CGAL::Uncertain<bool> cond, const Then& then, const Else& otherwise) {
  if (cond.is_certain()) return cond.make_certain() ? then() : otherwise();
  return hull(then(), otherwise());
}
template <class Then, class Else>
auto when(bool cond, const Then& then, const Else& otherwise) {
  return cond ? then() : otherwise();
}

inline Interval smaller(const Interval& a, const Interval& b) { return CGAL::min(a, b); }
template <class NT>
NT smaller(const NT& a, const NT& b) {
  return a < b ? a : b;
}

// Both conditions hold (evaluating both: they are side-effect free).
inline CGAL::Uncertain<bool> both(CGAL::Uncertain<bool> a, CGAL::Uncertain<bool> b) { return a & b; }
inline bool both(bool a, bool b) { return a && b; }

// The verdict of a comparison: throws for an undecided interval comparison.
inline bool verdict(CGAL::Uncertain<bool> b) { return b.make_certain(); }
inline bool verdict(bool b) { return b; }

inline double approx(const Interval& x) { return CGAL::to_double(x); }
inline double approx(const Real& x) { return CGAL::to_double(x); }

// ---- vectors ----------------------------------------------------------------------------------

template <class NT>
P<NT> point(const Vec2& v) {
  return {NT(v.x()), NT(v.y())};
}
template <class NT>
P<NT> operator-(const P<NT>& a, const P<NT>& b) {
  return {a.x - b.x, a.y - b.y};
}
template <class NT>
P<NT> operator+(const P<NT>& a, const P<NT>& b) {
  return {a.x + b.x, a.y + b.y};
}
template <class NT>
P<NT> operator*(const NT& s, const P<NT>& a) {
  return {s * a.x, s * a.y};
}
template <class NT>
NT dot(const P<NT>& a, const P<NT>& b) {
  return a.x * b.x + a.y * b.y;
}
template <class NT>
NT cross(const P<NT>& a, const P<NT>& b) {
  return a.x * b.y - a.y * b.x;
}
template <class NT>
NT norm2(const P<NT>& a) {
  return a.x * a.x + a.y * a.y;
}
template <class NT>
NT norm(const P<NT>& a) {
  return CGAL::sqrt(norm2(a));
}
template <class NT>
P<NT> perp(const P<NT>& a) {  // a turned a quarter anticlockwise
  return {-a.y, a.x};
}
template <class NT>
Vec2 approx(const P<NT>& p) {
  return {approx(p.x), approx(p.y)};
}

// ---- geometry, generic in NT ----------------------------------------------------------------

template <class NT>
CircleRelation relation_of(const Disk& a, const Disk& b) {
  const NT d2 = norm2(point<NT>(b.center) - point<NT>(a.center));
  const NT ra(a.radius);
  const NT rb(b.radius);
  const NT sum2 = (ra + rb) * (ra + rb);
  const NT diff2 = (ra - rb) * (ra - rb);
  if (verdict(d2 == NT(0)) && verdict(ra == rb)) return CircleRelation::Coincident;
  if (verdict(d2 > sum2)) return CircleRelation::Separate;
  if (verdict(d2 == sum2)) return CircleRelation::ExternalTangent;
  if (verdict(d2 > diff2)) return CircleRelation::Crossing;
  if (verdict(d2 == diff2)) return CircleRelation::InternalTangent;
  return CircleRelation::Nested;
}

// The point of the centre line midway across the gap |cb - ca| - ra - rb (the tangent point
// when the gap is zero): ca + (1/2 + (ra - rb) / (2 d)) (cb - ca).
template <class NT>
P<NT> gap_midpoint(const Disk& a, const Disk& b) {
  const P<NT> ca = point<NT>(a.center);
  const P<NT> delta = point<NT>(b.center) - ca;
  const NT s = NT(0.5) + (NT(a.radius) - NT(b.radius)) / (NT(2) * norm(delta));
  return ca + s * delta;
}

// Where internally tangent circles touch: ca + ra / (ra - rb) (cb - ca).
template <class NT>
P<NT> internal_touch(const Disk& a, const Disk& b) {
  const P<NT> ca = point<NT>(a.center);
  const NT ra(a.radius);
  return ca + (ra / (ra - NT(b.radius))) * (point<NT>(b.center) - ca);
}

// The crossing points of two circles: ca + k delta +- sqrt(D) / (2 d2) perp(delta), with
// k = m / (2 d2), m = d2 + ra^2 - rb^2, D = 4 ra^2 d2 - m^2 (> 0 when they cross). `left` is to
// the left of the directed line ca -> cb.
template <class NT>
NT discriminant_of(const Disk& a, const Disk& b) {
  const NT d2 = norm2(point<NT>(b.center) - point<NT>(a.center));
  const NT ra2 = NT(a.radius) * NT(a.radius);
  const NT m = d2 + ra2 - NT(b.radius) * NT(b.radius);
  return NT(4) * ra2 * d2 - m * m;
}
inline Interval discriminant(const Disk& a, const Disk& b, const Interval&) { return discriminant_of<Interval>(a, b); }
// For CORE the discriminant enters as an exact rational leaf: built from differences, its
// floating-point filter value could be slightly negative near tangency, and CORE then reports
// a "possible negative sqrt" in a diagnostics file in the working directory.
inline Real discriminant(const Disk& a, const Disk& b, const Real&) {
  return Real(discriminant_of<CORE::BigRat>(a, b));
}

template <class NT>
void crossing_points(const Disk& a, const Disk& b, P<NT>& left, P<NT>& right) {
  const P<NT> ca = point<NT>(a.center);
  const P<NT> delta = point<NT>(b.center) - ca;
  const NT d2 = norm2(delta);
  const NT ra2 = NT(a.radius) * NT(a.radius);
  const NT m = d2 + ra2 - NT(b.radius) * NT(b.radius);
  const NT twice_d2 = NT(2) * d2;
  const NT h = CGAL::sqrt(discriminant(a, b, NT{})) / twice_d2;
  const P<NT> foot = ca + (m / twice_d2) * delta;
  const P<NT> side = h * perp(delta);
  left = foot + side;
  right = foot - side;
}

// Squared distance from u to the closed segment pq (polynomial when p == q or at an end,
// a quotient with denominator |q - p|^2 in between): returned as numerator / denominator.
template <class NT>
struct Ratio {
  NT num;
  NT den;
};
template <class NT>
Ratio<NT> segment_distance2(const P<NT>& u, const P<NT>& p, const P<NT>& q) {
  const P<NT> f = q - p;
  const P<NT> w = u - p;
  const NT f2 = norm2(f);
  const NT along = dot(w, f);
  const NT one(1);
  // along <= 0 (this covers p == q): nearest is p; along >= f2: q; else the foot on the line.
  const NT num = when(
      along <= NT(0), [&] { return norm2(w); },
      [&] {
        return when(
            along >= f2, [&] { return norm2(u - q); },
            [&] {
              const NT c = cross(f, w);
              return c * c;
            });
      });
  const NT den = when(
      along <= NT(0), [&] { return one; },
      [&] {
        return when(
            along >= f2, [&] { return one; }, [&] { return f2; });
      });
  return {num, den};
}

// Distance of v from the ray { t g : t >= 0 }.
template <class NT>
NT distance_to_ray(const P<NT>& v, const P<NT>& g) {
  return when(
      dot(v, g) <= NT(0), [&] { return norm(v); }, [&] { return CGAL::abs(cross(v, g)) / norm(g); });
}

// Distance of v from the cone { s g1 + t g2 : s, t >= 0 } of two distinct normals: a wedge,
// or a line when they are opposite (a ray when parallel). The inside test uses the orientation
// of (g1, g2) rather than dividing by it, so nearly parallel normals do not blur it.
template <class NT>
NT distance_to_wedge(const P<NT>& v, const P<NT>& g1, const P<NT>& g2) {
  const NT c = cross(g1, g2);
  const NT left_of_g1 = cross(g1, v);
  const NT right_of_g2 = cross(v, g2);
  const NT zero(0);
  const auto outside = [&] { return smaller(distance_to_ray(v, g1), distance_to_ray(v, g2)); };
  const auto parallel = [&] {
    return when(
        dot(g1, g2) > zero, [&] { return distance_to_ray(v, g1); },
        [&] { return CGAL::abs(cross(v, g1)) / norm(g1); });  // opposite normals: a line
  };
  const auto counter_clockwise = [&] {
    return when(
        both(left_of_g1 >= zero, right_of_g2 >= zero), [&] { return zero; }, outside);
  };
  const auto clockwise = [&] {
    return when(
        both(left_of_g1 <= zero, right_of_g2 <= zero), [&] { return zero; }, outside);
  };
  return when(c == zero, parallel, [&] { return when(c > zero, counter_clockwise, clockwise); });
}

template <class NT>
NT region_distance_of(const P<NT>& u, const Disk& a, const Disk& b, RegionShape shape) {
  const P<NT> ca = point<NT>(a.center);
  const P<NT> cb = point<NT>(b.center);
  const NT ra(a.radius);
  const NT rb(b.radius);
  const NT zero(0);
  switch (shape) {
    case RegionShape::Point: return norm(u - gap_midpoint<NT>(a, b));
    case RegionShape::DiskA:
    case RegionShape::DiskB: {
      const P<NT> w = u - (shape == RegionShape::DiskA ? ca : cb);
      const NT r = shape == RegionShape::DiskA ? ra : rb;
      return when(
          norm2(w) <= r * r, [&] { return zero; }, [&] { return norm(w) - r; });
    }
    case RegionShape::Lens: {
      const P<NT> wa = u - ca;
      const P<NT> wb = u - cb;
      const auto in_a = norm2(wa) <= ra * ra;
      const auto in_b = norm2(wb) <= rb * rb;
      // Outside a convex lens the nearest point is the projection onto one circle when p is
      // outside that disk and the projection lies in the other disk, else a corner.
      const auto corners = [&] {
        P<NT> left;
        P<NT> right;
        crossing_points<NT>(a, b, left, right);
        return smaller(norm(u - left), norm(u - right));
      };
      const auto via_b = [&] {
        return when(in_b, corners, [&] {
          const NT lb = norm(wb);
          const P<NT> proj = cb + (rb / lb) * wb;
          return when(
              norm2(proj - ca) <= ra * ra, [&] { return lb - rb; }, corners);
        });
      };
      const auto outside = [&] {
        return when(in_a, via_b, [&] {
          const NT la = norm(wa);
          const P<NT> proj = ca + (ra / la) * wa;
          return when(
              norm2(proj - cb) <= rb * rb, [&] { return la - ra; }, via_b);
        });
      };
      return when(
          both(in_a, in_b), [&] { return zero; }, outside);
    }
    case RegionShape::Empty:  // decided by the caller: no point to measure against
      break;
  }
  return zero;
}

}  // namespace

Relation circle_relation(const Disk& a, const Disk& b, double tol) {
  Relation out;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const Interval d = norm(point<Interval>(b.center) - point<Interval>(a.center));
    out.centre_distance = approx(d);
    out.gap = approx(d - (Interval(a.radius) + Interval(b.radius)));
  }
  struct Decided {
    CircleRelation relation;
    bool gap_within;
  };
  const Decided decided = filtered<Polynomial>([&](auto tag) {
    using NT = decltype(tag);
    const NT d2 = norm2(point<NT>(b.center) - point<NT>(a.center));
    const NT reach = NT(a.radius) + NT(b.radius) + NT(tol);
    return Decided{relation_of<NT>(a, b), verdict(d2 <= reach * reach)};
  });
  out.relation = decided.relation;
  out.gap_within = decided.gap_within;
  return out;
}

Excess disk_excess(const Vec2& p, const Disk& d, double tol) {
  Excess out;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    out.value = approx(norm(point<Interval>(p) - point<Interval>(d.center)) - Interval(d.radius));
  }
  // |p - c| - r <= t  <=>  |p - c|^2 <= (r + t)^2, and >= -t  <=>  r - t <= 0 or |p - c|^2 >= (r - t)^2.
  struct Decided {
    bool inside;
    bool within;
    bool near_boundary;
  };
  const Decided decided = filtered<Polynomial>([&](auto tag) {
    using NT = decltype(tag);
    const NT dist2 = norm2(point<NT>(p) - point<NT>(d.center));
    const NT r(d.radius);
    const NT hi = r + NT(tol);
    const NT lo = r - NT(tol);
    const bool near = d.radius <= tol || verdict(dist2 >= lo * lo);
    return Decided{verdict(dist2 <= r * r), verdict(dist2 <= hi * hi), near};
  });
  out.inside = decided.inside;
  out.within = decided.within;
  out.near_boundary = decided.near_boundary;
  return out;
}

Measure region_distance(const Vec2& p, const Disk& a, const Disk& b, RegionShape shape, double tol) {
  if (shape == RegionShape::Empty) return {kInf, false};
  return filtered<Real>([&](auto tag) {
    using NT = decltype(tag);
    const NT dist = region_distance_of(point<NT>(p), a, b, shape);
    return Measure{approx(dist), verdict(dist <= NT(tol))};
  });
}

Corner nearest_corner(const Vec2& p, const Disk& a, const Disk& b, double tol) {
  return filtered<Real>([&](auto tag) {
    using NT = decltype(tag);
    const P<NT> u = point<NT>(p);
    P<NT> best{NT(0), NT(0)};
    switch (relation_of<NT>(a, b)) {
      case CircleRelation::Crossing: {
        P<NT> left;
        P<NT> right;
        crossing_points<NT>(a, b, left, right);
        best = when(
            norm2(u - left) <= norm2(u - right), [&] { return left; }, [&] { return right; });
        break;
      }
      case CircleRelation::ExternalTangent: best = gap_midpoint<NT>(a, b); break;
      case CircleRelation::InternalTangent: best = internal_touch<NT>(a, b); break;
      case CircleRelation::Separate: {
        const NT d = norm(point<NT>(b.center) - point<NT>(a.center));
        if (!verdict(d - (NT(a.radius) + NT(b.radius)) <= NT(tol))) return Corner{false, {0.0, 0.0}, {kInf, false}};
        best = gap_midpoint<NT>(a, b);
        break;
      }
      case CircleRelation::Nested:
      case CircleRelation::Coincident: return Corner{false, {0.0, 0.0}, {kInf, false}};
    }
    const NT dist = norm(u - best);
    return Corner{true, approx(best), {approx(dist), verdict(dist <= NT(tol))}};
  });
}

Measure segment_distance(const Vec2& u, const Vec2& p, const Vec2& q, double tol) {
  Measure out;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const Ratio<Interval> r = segment_distance2(point<Interval>(u), point<Interval>(p), point<Interval>(q));
    out.value = approx(CGAL::sqrt(r.num / r.den));
  }
  out.within = filtered<Polynomial>([&](auto tag) {
    using NT = decltype(tag);
    const Ratio<NT> r = segment_distance2(point<NT>(u), point<NT>(p), point<NT>(q));
    return verdict(r.num <= NT(tol) * NT(tol) * r.den);
  });
  return out;
}

bool within_distance(const Vec2& p, const Vec2& q, double tol) {
  return filtered<Polynomial>([&](auto tag) {
    using NT = decltype(tag);
    return verdict(norm2(point<NT>(q) - point<NT>(p)) <= NT(tol) * NT(tol));
  });
}

ConeMeasure cone_distance(const Vec2& from_prev, const Vec2& prev, const Vec2& from_next, const Vec2& next,
                          const std::vector<NormalSource>& normals, double tol) {
  return filtered<Real>([&](auto tag) {
    using NT = decltype(tag);
    const P<NT> to_prev = point<NT>(prev) - point<NT>(from_prev);
    const P<NT> to_next = point<NT>(next) - point<NT>(from_next);
    const P<NT> v = (NT(1) / norm(to_prev)) * to_prev + (NT(1) / norm(to_next)) * to_next;
    std::vector<P<NT>> g;
    g.reserve(normals.size());
    for (const NormalSource& n : normals) g.push_back(point<NT>(n.point) - point<NT>(n.centre));
    // In the plane the cone of several vectors is the union of the cones of their pairs
    // (Caratheodory), so its distance is the smallest over single rays and pairs.
    const NT bend = norm(v);
    NT dist = bend;
    for (std::size_t i = 0; i < g.size(); ++i) {
      dist = smaller(dist, distance_to_ray(v, g[i]));
      for (std::size_t j = i + 1; j < g.size(); ++j) dist = smaller(dist, distance_to_wedge(v, g[i], g[j]));
    }
    return ConeMeasure{approx(bend), {approx(dist), verdict(dist <= NT(tol))}};
  });
}

}  // namespace cellfly::geometry::exact
