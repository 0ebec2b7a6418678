#pragma once

#include "cellfly/geometry/lens.hpp"

namespace cellfly::geometry {

/// A lens with its corners computed once: the hot loops (the paper iteration, the dual
/// bounds) query the same lens thousands of times.
struct PreparedLens {
  Lens lens;
  CircleIntersection corners;

  PreparedLens() = default;
  PreparedLens(const Disk& a, const Disk& b) : lens{a, b}, corners(intersect_circles(a, b)) {}

  /// Same answer as Lens::minimise_linear, without recomputing the corners.
  [[nodiscard]] Vec2 minimise_linear(const Vec2& c) const;
};

}  // namespace cellfly::geometry
