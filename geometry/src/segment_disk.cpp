#include "cellfly/geometry/segment_disk.hpp"

#include <algorithm>
#include <cmath>

namespace cellfly::geometry {

namespace {

std::optional<Interval> interval_within(const Vec2& p, const Vec2& q, const Vec2& center, double r) {
  const Vec2 f = q - p;
  const Vec2 m = p - center;
  const double a = f.squaredNorm();
  const double c = m.squaredNorm() - r * r;
  if (a <= 1e-300) {
    if (c <= 0.0) return Interval{0.0, 1.0};
    return std::nullopt;
  }
  const double b = m.dot(f);  // half of the usual linear coefficient
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  // Numerically stable pair of roots of a s^2 + 2 b s + c = 0.
  double s1;
  double s2;
  if (b >= 0.0) {
    const double k = -b - root;
    s1 = k / a;
    s2 = (k != 0.0) ? c / k : 0.0;
  } else {
    const double k = -b + root;
    s2 = k / a;
    s1 = c / k;
  }
  if (s1 > s2) std::swap(s1, s2);
  const Interval out{std::max(0.0, s1), std::min(1.0, s2)};
  if (out.empty()) return std::nullopt;
  return out;
}

}  // namespace

std::optional<Interval> segment_disk_interval(const Vec2& p, const Vec2& q, const Disk& d) {
  return interval_within(p, q, d.center, d.radius + slack(d.radius));
}

std::optional<Interval> segment_disk_interval_strict(const Vec2& p, const Vec2& q, const Disk& d) {
  return interval_within(p, q, d.center, d.radius);
}

double point_segment_distance(const Vec2& x, const Vec2& p, const Vec2& q) {
  const Vec2 f = q - p;
  const double a = f.squaredNorm();
  if (a <= 0.0) return (x - p).norm();
  const double s = std::clamp((x - p).dot(f) / a, 0.0, 1.0);
  return (p + s * f - x).norm();
}

}  // namespace cellfly::geometry
