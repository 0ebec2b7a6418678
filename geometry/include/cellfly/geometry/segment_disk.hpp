#pragma once

#include <optional>

#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry {

/// A closed parameter interval [lo, hi] of a segment p + s (q - p), s in [0, 1].
struct Interval {
  double lo = 0.0;
  double hi = 1.0;
  [[nodiscard]] bool empty() const { return lo > hi; }
};

/// The parameters s in [0, 1] for which p + s (q - p) lies in the disk (with tolerance),
/// or nothing when the segment misses it. A zero-length segment gives [0, 1] or nothing.
std::optional<Interval> segment_disk_interval(const Vec2& p, const Vec2& q, const Disk& d);
/// The same with no tolerance: the chord of the true circle (double arithmetic, not exact).
/// Points constructed from it lie on or inside the circle up to rounding, not up to the slack.
std::optional<Interval> segment_disk_interval_strict(const Vec2& p, const Vec2& q, const Disk& d);

/// Where the line m + s f (m relative to a circle's centre, f_squared = |f|^2 > 0) crosses the
/// circle of the given radius: s in [lo, hi] when it meets it; `closest` is the parameter of
/// its closest approach and `foot_squared` that approach's squared distance from the centre.
struct LineCrossing {
  bool meets = false;
  double lo = 0.0;
  double hi = 0.0;
  double closest = 0.0;
  double foot_squared = 0.0;
};
LineCrossing line_crossing(const Vec2& m, const Vec2& f, double f_squared, double radius);

/// Distance from point x to the segment pq.
double point_segment_distance(const Vec2& x, const Vec2& p, const Vec2& q);

}  // namespace cellfly::geometry
