#pragma once

#include <array>

#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry {

/// How two circles meet.
enum class CircleRelation {
  Separate,         ///< disks disjoint
  ExternalTangent,  ///< disks touch at one point from outside
  Crossing,         ///< circles cross at two points
  InternalTangent,  ///< one disk inside the other, circles touch at one point
  Nested,           ///< one disk strictly inside the other, circles disjoint
  Coincident,       ///< same circle
};

/// The intersection points of the two boundary circles (0, 1 or 2 of them).
/// For two points, points[0] is to the left of the directed line a.center -> b.center.
struct CircleIntersection {
  CircleRelation relation = CircleRelation::Separate;
  int count = 0;
  std::array<Vec2, 2> points{};
};

/// Intersection of the circles bounding a and b, with the tolerance of tolerance.hpp for
/// tangency (near-tangent circles are reported tangent, with the one midpoint).
CircleIntersection intersect_circles(const Disk& a, const Disk& b);

}  // namespace cellfly::geometry
