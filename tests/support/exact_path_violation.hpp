#pragma once

// How far a plan's path leaves the union of its scenario's disks, decided exactly
// (geometry::exact_segment_coverage, no tolerance).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"
#include "cellfly/geometry/exact_coverage.hpp"

namespace cellfly::testing {

/// The largest violation bound over the path's segments against every disk of the scenario:
/// 0 exactly when each segment lies in the union, else a positive rigorous upper bound.
inline double exact_path_violation(const core::Scenario& sc, const core::PlanResult& r) {
  const std::vector<geometry::Disk> disks = sc.disks();
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < r.waypoints.size(); ++k) {
    const geometry::SegmentCoverage c = geometry::exact_segment_coverage(r.waypoints[k], r.waypoints[k + 1], disks);
    if (!c.covered) worst = std::max(worst, std::max(c.max_violation_m, 1e-300));
  }
  return worst;
}

}  // namespace cellfly::testing
