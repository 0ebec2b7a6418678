#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry {

Vec2 clamp_into(const Disk& d, const Vec2& p) {
  const Vec2 offset = p - d.center;
  const double dist = offset.norm();
  if (dist <= d.radius) return p;
  return d.center + offset * (d.radius / dist);
}

bool disks_overlap(const Disk& a, const Disk& b) {
  const double reach = a.radius + b.radius + slack(a.radius) + slack(b.radius);
  return (a.center - b.center).squaredNorm() <= reach * reach;
}

}  // namespace cellfly::geometry
