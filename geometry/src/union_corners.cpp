#include "cellfly/geometry/union_corners.hpp"

#include "cellfly/geometry/circle_intersection.hpp"

namespace cellfly::geometry {

std::vector<UnionCorner> union_corners(const DiskIndex& index) {
  std::vector<UnionCorner> out;
  for (const auto& [i, j] : index.overlapping_pairs()) {
    const CircleIntersection x =
        intersect_circles(index.disk(static_cast<std::size_t>(i)), index.disk(static_cast<std::size_t>(j)));
    if (x.relation == CircleRelation::Coincident || x.relation == CircleRelation::Nested) continue;
    for (int k = 0; k < x.count; ++k) {
      const Vec2& p = x.points[static_cast<std::size_t>(k)];
      if (!index.strictly_inside_other(p, i, j)) out.push_back({p, i, j});
    }
  }
  return out;
}

bool may_bend_arriving(const UnionCorner& c, const Vec2& direction, const DiskIndex& index) {
  // Locally the outside of disk k is the open half-plane beyond its tangent at c, so a
  // direction with a clearly positive component along both outward normals leaves the union.
  const double len = direction.norm();
  if (len == 0.0) return true;
  const Vec2 na = (c.point - index.disk(static_cast<std::size_t>(c.disk_a)).center).normalized();
  const Vec2 nb = (c.point - index.disk(static_cast<std::size_t>(c.disk_b)).center).normalized();
  constexpr double kAngleTol = 1e-9;
  return !(direction.dot(na) > kAngleTol * len && direction.dot(nb) > kAngleTol * len);
}

}  // namespace cellfly::geometry
