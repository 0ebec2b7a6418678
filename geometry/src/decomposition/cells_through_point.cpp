#include <algorithm>

#include "cellfly/geometry/coverage_decomposition.hpp"
#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::geometry {

void add_cells_through(const CoverageDecomposition& dec, const Vec2& p, double tol, std::vector<int>& cells) {
  for (std::size_t k = 0; k < cells.size(); ++k) {
    for (int pi : dec.portals_of(cells[k])) {
      const Portal& portal = dec.portals[static_cast<std::size_t>(pi)];
      if (point_segment_distance(p, portal.end0, portal.end1) > tol) continue;
      const int other = portal.other(cells[k]);
      if (std::find(cells.begin(), cells.end(), other) == cells.end()) cells.push_back(other);
    }
  }
}

}  // namespace cellfly::geometry
