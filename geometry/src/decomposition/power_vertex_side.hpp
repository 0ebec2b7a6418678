#pragma once

#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry {

/// The exact side of the power vertex (weighted circumcentre) of three disks whose centres are
/// not collinear: -1 inside the disks, 0 on their three circles (a point they all pass through),
/// +1 outside. The weights are the radii squared in double, rounded to nearest, as the
/// decomposition's triangulation has them; the decision on them is exact.
int power_vertex_side(const Disk& a, const Disk& b, const Disk& c);

}  // namespace cellfly::geometry
