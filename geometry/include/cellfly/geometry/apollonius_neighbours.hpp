#pragma once

#include <utility>
#include <vector>

#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry {

/// Pairs of disks among which a minimum spanning tree of the complete graph of gaps
/// |ci - cj| - ri - rj lies (docs/math.md section 10): the edges of the additively weighted
/// Delaunay graph (CGAL's Apollonius graph, exact predicates) of the disks that are not inside
/// another, and for every other disk (inside another, or a repeat of one) one pair with a disk
/// that contains it. About 3n pairs, O(n log n) expected time; each pair once, (i, j) with i != j.
std::vector<std::pair<int, int>> apollonius_neighbours(const std::vector<Disk>& disks);

}  // namespace cellfly::geometry
