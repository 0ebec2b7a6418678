#include "cellfly/geometry/segment_disk.hpp"

#include <algorithm>
#include <cmath>

namespace cellfly::geometry {

std::optional<Interval> segment_disk_interval(const Vec2& p, const Vec2& q, const Disk& d) {
  // Crossings are computed on the true circle, so constructed points lie on it; the
  // tolerance only decides whether a segment that misses by a hair still touches.
  const Vec2 f = q - p;
  const Vec2 m = p - d.center;
  const double a = f.squaredNorm();
  const double c = m.squaredNorm() - d.radius * d.radius;
  const double r_tol = d.radius + slack(d.radius);
  if (a <= 1e-300) {
    if (m.squaredNorm() <= r_tol * r_tol) return Interval{0.0, 1.0};
    return std::nullopt;
  }
  const double b = m.dot(f);  // half of the usual linear coefficient
  const double disc = b * b - a * c;
  double s1;
  double s2;
  if (disc >= 0.0) {
    const double root = std::sqrt(disc);
    // Numerically stable pair of roots of a s^2 + 2 b s + c = 0.
    const double k = b >= 0.0 ? -b - root : -b + root;
    s1 = k / a;
    s2 = k != 0.0 ? c / k : 0.0;
    if (s1 > s2) std::swap(s1, s2);
  } else {
    // The line misses the circle; it touches within tolerance when its closest approach does.
    const double closest = -b / a;
    const Vec2 foot = m + closest * f;
    if (foot.squaredNorm() > r_tol * r_tol) return std::nullopt;
    s1 = s2 = closest;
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
  const double b = m.dot(f);
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  const double k = b >= 0.0 ? -b - root : -b + root;
  double s1 = k / a;
  double s2 = k != 0.0 ? c / k : 0.0;
  if (s1 > s2) std::swap(s1, s2);
  const Interval out{std::max(0.0, s1), std::min(1.0, s2)};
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
