#pragma once

#include <optional>

#include "cellfly/geometry/circle_intersection.hpp"
#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::geometry {

/// The handover region between two consecutive stations: the intersection of their disks.
/// Boundary "a" is the circle of `a` (the station being left), boundary "b" that of `b`.
struct Lens {
  Disk a;
  Disk b;

  [[nodiscard]] bool empty() const { return !disks_overlap(a, b); }
  [[nodiscard]] bool contains(const Vec2& p) const { return a.contains(p) && b.contains(p); }
  /// The corners: intersection points of the two circles (none when nested or disjoint).
  [[nodiscard]] CircleIntersection corners() const { return intersect_circles(a, b); }

  /// The part of the segment pq inside the lens, or nothing. Whether the segment meets the
  /// lens is decided with tolerance; the interval is that of the true circles (so that points
  /// built from its ends stay inside both disks), or, when the segment only touches the lens
  /// within tolerance, the single parameter in the middle of the tolerant overlap.
  [[nodiscard]] std::optional<Interval> clip(const Vec2& p, const Vec2& q) const;

  /// The two ends of the lens's chord along the line of centres, from the paper's initial
  /// polyline g_a -> g_b: `on_a` is the end on circle a (boundary "a"), `on_b` the end on
  /// circle b. When a disk contains the other the end lies on the smaller circle instead.
  struct CentreLineEnds {
    Vec2 on_a;
    Vec2 on_b;
  };
  [[nodiscard]] CentreLineEnds centre_line_ends(const Vec2& fallback_direction) const;

  /// A point of the lens minimising c . u (the support point in direction -c).
  [[nodiscard]] Vec2 minimise_linear(const Vec2& c) const;
};

}  // namespace cellfly::geometry
