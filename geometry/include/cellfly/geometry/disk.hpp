#pragma once

#include "cellfly/geometry/tolerance.hpp"
#include "cellfly/geometry/vec2.hpp"

namespace cellfly::geometry {

/// A closed coverage disk { x : |x - center| <= radius }.
struct Disk {
  Vec2 center{0.0, 0.0};
  double radius = 0.0;

  /// Membership with the hot-path tolerance of tolerance.hpp.
  [[nodiscard]] bool contains(const Vec2& p) const {
    const double r = radius + slack(radius);
    return (p - center).squaredNorm() <= r * r;
  }
  /// Membership with no tolerance (double arithmetic, not exact).
  [[nodiscard]] bool contains_strict(const Vec2& p) const { return (p - center).squaredNorm() <= radius * radius; }
  /// Signed distance to the circle: negative inside.
  [[nodiscard]] double signed_distance(const Vec2& p) const { return (p - center).norm() - radius; }
};

/// The point of the closed disk nearest to p (p itself when inside).
Vec2 clamp_into(const Disk& d, const Vec2& p);

/// Whether two disks share at least one point (tangency counts), with tolerance.
bool disks_overlap(const Disk& a, const Disk& b);

}  // namespace cellfly::geometry
