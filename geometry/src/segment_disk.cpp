#include "cellfly/geometry/segment_disk.hpp"

#include <algorithm>
#include <cmath>

namespace cellfly::geometry {

LineCrossing line_crossing(const Vec2& m, const Vec2& f, double f_squared, double radius) {
  // Through the closest approach: the half-chord comes from r^2 - |foot|^2, both of the
  // circle's size, where b^2 - a c would cancel terms of the size of |m|^2 (a 1 m disk seen
  // from 100 km away kept only 6 of its digits that way).
  LineCrossing out;
  out.closest = -m.dot(f) / f_squared;
  const Vec2 foot = m + out.closest * f;
  out.foot_squared = foot.squaredNorm();
  const double distance = std::sqrt(out.foot_squared);
  const double w = (radius - distance) * (radius + distance);
  if (w < 0.0) return out;
  out.meets = true;
  const double half = std::sqrt(w / f_squared);
  out.lo = out.closest - half;
  out.hi = out.closest + half;
  return out;
}

std::optional<Interval> segment_disk_interval(const Vec2& p, const Vec2& q, const Disk& d) {
  // Crossings are computed on the true circle, so constructed points lie on it; the
  // tolerance only decides whether a segment that misses by a hair still touches.
  const Vec2 f = q - p;
  const Vec2 m = p - d.center;
  const double a = f.squaredNorm();
  const double r_tol = d.radius + slack(d.radius);
  if (a <= 1e-300) {
    if (m.squaredNorm() <= r_tol * r_tol) return Interval{0.0, 1.0};
    return std::nullopt;
  }
  double s1;
  double s2;
  const LineCrossing cross = line_crossing(m, f, a, d.radius);
  if (cross.meets) {
    s1 = cross.lo;
    s2 = cross.hi;
  } else {
    // The line misses the circle; it touches within tolerance when its closest approach does.
    if (cross.foot_squared > r_tol * r_tol) return std::nullopt;
    s1 = s2 = cross.closest;
  }
  Interval out{std::max(0.0, s1), std::min(1.0, s2)};
  if (out.empty()) {
    // An end point inside within tolerance keeps that end (rounded constructions).
    if (s2 < 0.0 && m.squaredNorm() <= r_tol * r_tol) return Interval{0.0, 0.0};
    if (s1 > 1.0 && (q - d.center).squaredNorm() <= r_tol * r_tol) return Interval{1.0, 1.0};
    return std::nullopt;
  }
  return out;
}

std::optional<Interval> segment_disk_interval_strict(const Vec2& p, const Vec2& q, const Disk& d) {
  const Vec2 f = q - p;
  const Vec2 m = p - d.center;
  const double a = f.squaredNorm();
  const double c = m.squaredNorm() - d.radius * d.radius;
  if (a <= 1e-300) {
    if (c <= 0.0) return Interval{0.0, 1.0};
    return std::nullopt;
  }
  const LineCrossing cross = line_crossing(m, f, a, d.radius);
  if (!cross.meets) return std::nullopt;
  const Interval out{std::max(0.0, cross.lo), std::min(1.0, cross.hi)};
  if (out.empty()) return std::nullopt;
  return out;
}

double point_segment_distance(const Vec2& x, const Vec2& p, const Vec2& q) {
  const Vec2 f = q - p;
  const double a = f.squaredNorm();
  if (a <= 0.0) return (x - p).norm();
  const double s = std::clamp((x - p).dot(f) / a, 0.0, 1.0);
  return (p + s * f - x).norm();
}

}  // namespace cellfly::geometry
