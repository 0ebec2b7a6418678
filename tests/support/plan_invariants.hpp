#pragma once

// What every feasible answer must satisfy, whatever the method: it starts at the start, ends
// at the goal, each leg lies in its station's disk (both ends in the closed disk, with the
// tolerance of tolerance.hpp; a disk is convex), consecutive stations overlap, the length is
// the polyline's and at least the straight distance. Returns "" or the first violation.

#include <cmath>
#include <sstream>
#include <string>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::testing {

inline std::string plan_violation(const core::Scenario& sc, const core::PlanResult& r) {
  std::ostringstream why;
  why.precision(17);
  if (!r.feasible()) return "";
  const std::size_t n = r.sequence.size();
  if (n == 0) return "feasible with an empty sequence";
  if (r.waypoints.size() != n + 1) {
    why << r.waypoints.size() << " waypoints for " << n << " stations";
    return why.str();
  }
  if (r.waypoints.front() != sc.start) return "does not start at the start";
  if (r.waypoints.back() != sc.goal) return "does not end at the goal";
  double length = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const int b = r.sequence[k];
    if (b < 0 || static_cast<std::size_t>(b) >= sc.stations.size()) return "station index out of range";
    const geometry::Disk d = sc.disk(static_cast<std::size_t>(b));
    for (const geometry::Vec2& p : {r.waypoints[k], r.waypoints[k + 1]}) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return "a waypoint is not finite";
      if (!d.contains(p)) {
        why << "leg " << k << " leaves station " << b << ": point (" << p.x() << ", " << p.y() << ") is "
            << d.signed_distance(p) << " m outside";
        return why.str();
      }
    }
    if (k + 1 < n && !geometry::disks_overlap(d, sc.disk(static_cast<std::size_t>(r.sequence[k + 1])))) {
      return "consecutive stations do not overlap";
    }
    length += (r.waypoints[k + 1] - r.waypoints[k]).norm();
  }
  const double scale = std::max(1.0, length);
  if (!(std::abs(length - r.length) <= 1e-9 * scale)) {
    why << "length " << r.length << " is not the polyline's " << length;
    return why.str();
  }
  const double straight = (sc.goal - sc.start).norm();
  if (!(r.length >= straight * (1.0 - 1e-12) - 1e-9)) {
    why << "length " << r.length << " below the straight distance " << straight;
    return why.str();
  }
  if (r.handovers.size() + 1 != n) return "handover count does not match the sequence";
  return "";
}

}  // namespace cellfly::testing
