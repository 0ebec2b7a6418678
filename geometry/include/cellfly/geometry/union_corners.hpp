#pragma once

#include <vector>

#include "cellfly/geometry/disk_index.hpp"

namespace cellfly::geometry {

/// A corner of the boundary of a union of disks: an intersection point of the circles of
/// disks `disk_a` < `disk_b` that lies in no other disk's interior (docs/math.md section 6 "Global optimum").
/// Tangent pairs give their touching point.
struct UnionCorner {
  Vec2 point{0.0, 0.0};
  int disk_a = -1;
  int disk_b = -1;
};

/// Every corner of the union of the indexed disks, ordered by (disk_a, disk_b). Points where
/// three or more circles meet appear once per pair of circles.
std::vector<UnionCorner> union_corners(const DiskIndex& index);

/// Whether a path through corner c that arrives along `direction` could bend there: false
/// when the direction points into the wedge outside both disks at c (the straight
/// continuation leaves the union at once, so the line through c is not a supporting line of
/// the obstacle and no shortest path bends at c after arriving that way).
bool may_bend_arriving(const UnionCorner& c, const Vec2& direction, const DiskIndex& index);

}  // namespace cellfly::geometry
