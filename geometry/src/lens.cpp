#include "cellfly/geometry/lens.hpp"
#include "cellfly/geometry/prepared_lens.hpp"

#include <algorithm>

namespace cellfly::geometry {

std::optional<Interval> Lens::clip(const Vec2& p, const Vec2& q) const {
  const auto in_a = segment_disk_interval(p, q, a);
  if (!in_a) return std::nullopt;
  const auto in_b = segment_disk_interval(p, q, b);
  if (!in_b) return std::nullopt;
  const Interval both{std::max(in_a->lo, in_b->lo), std::min(in_a->hi, in_b->hi)};
  if (both.empty()) return std::nullopt;
  // Tolerant ends lie up to the slack outside the circles: an iteration that puts handover
  // points there and feeds them back drifts outward (docs/math.md section 8 "Numerical pitfalls"). Use the
  // true chord.
  const auto strict_a = segment_disk_interval_strict(p, q, a);
  const auto strict_b = segment_disk_interval_strict(p, q, b);
  if (strict_a && strict_b) {
    const Interval strict{std::max(strict_a->lo, strict_b->lo), std::min(strict_a->hi, strict_b->hi)};
    if (!strict.empty()) return strict;
  }
  const double mid = 0.5 * (both.lo + both.hi);
  return Interval{mid, mid};
}

Lens::CentreLineEnds Lens::centre_line_ends(const Vec2& fallback_direction) const {
  const Vec2 delta = b.center - a.center;
  const double d = delta.norm();
  Vec2 dir = d > 0.0 ? Vec2(delta / d) : fallback_direction;
  if (dir.squaredNorm() == 0.0) dir = Vec2(1.0, 0.0);
  dir.normalize();
  // Along the line a.center + s dir: disk a covers [-ra, ra], disk b covers [d - rb, d + rb].
  double hi = std::min(a.radius, d + b.radius);
  double lo = std::max(-a.radius, d - b.radius);
  if (lo > hi) lo = hi = 0.5 * (lo + hi);  // tangent within tolerance
  return {a.center + dir * hi, a.center + dir * lo};
}

namespace {

// A linear function over the intersection of two disks is minimised at the extreme point
// of one disk when that point lies in the other, and otherwise at a corner.
Vec2 minimise_linear_over(const Lens& lens, const CircleIntersection& corners, const Vec2& c) {
  const double norm = c.norm();
  if (norm == 0.0) return lens.centre_line_ends(Vec2(1.0, 0.0)).on_a;
  const Vec2 toward = -c / norm;
  const Vec2 extreme_a = lens.a.center + lens.a.radius * toward;
  if (lens.b.contains(extreme_a)) return extreme_a;
  const Vec2 extreme_b = lens.b.center + lens.b.radius * toward;
  if (lens.a.contains(extreme_b)) return extreme_b;
  if (corners.count == 0) return extreme_a;  // empty lens: no meaningful answer
  if (corners.count == 1) return corners.points[0];
  return c.dot(corners.points[0]) <= c.dot(corners.points[1]) ? corners.points[0] : corners.points[1];
}

}  // namespace

Vec2 Lens::minimise_linear(const Vec2& c) const { return minimise_linear_over(*this, corners(), c); }

Vec2 PreparedLens::minimise_linear(const Vec2& c) const { return minimise_linear_over(lens, corners, c); }

}  // namespace cellfly::geometry
