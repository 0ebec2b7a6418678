#include "cellfly/core/outage_pieces.hpp"

#include <algorithm>

#include "cellfly/geometry/exact_coverage.hpp"

namespace cellfly::core {

std::vector<OutagePiece> measure_outage_pieces(const std::vector<Disk>& disks, const std::vector<Vec2>& waypoints,
                                               double speed) {
  std::vector<OutagePiece> pieces;
  bool open = false;  // the last piece reaches the end of the previous segment
  for (std::size_t n = 1; n < waypoints.size(); ++n) {
    const Vec2& p = waypoints[n - 1];
    const Vec2& q = waypoints[n];
    if (p == q) continue;
    const geometry::SegmentCoverage c = geometry::exact_segment_coverage(p, q, disks);
    bool continued = false;
    for (const geometry::UncoveredPiece& u : c.uncovered) {
      const Vec2 a = p + u.lo * (q - p);
      const Vec2 b = p + u.hi * (q - p);
      if (open && u.lo_closed && !pieces.empty()) {
        pieces.back().to = b;
        pieces.back().length += (b - a).norm();
      } else {
        pieces.push_back({a, b, (b - a).norm(), 0.0});
      }
      continued = u.hi_closed;
    }
    open = continued;
  }
  for (OutagePiece& piece : pieces) piece.duration = piece.length / speed;
  return pieces;
}

OutageReport outage_report(const std::vector<Disk>& disks, const std::vector<Vec2>& waypoints, double speed,
                           const OutageLimits& limits) {
  OutageReport r;
  r.pieces = measure_outage_pieces(disks, waypoints, speed);
  for (const OutagePiece& piece : r.pieces) {
    r.max_duration = std::max(r.max_duration, piece.duration);
    r.total_duration += piece.duration;
  }
  r.max_limit_s = limits.max_duration_s;
  r.total_limit_s = limits.total_duration_s;
  return r;
}

bool meets_limits(const OutageReport& r, double slack_s) {
  const double max_s = r.max_limit_s.value_or(r.total_limit_s.value_or(0.0));
  const double total_s = r.total_limit_s.value_or(r.max_limit_s ? 1e300 : 0.0);
  return r.max_duration <= max_s + slack_s && r.total_duration <= total_s + slack_s;
}

std::vector<bool> pieces_within_max(const OutageReport& r, double slack_s) {
  const double max_s = r.max_limit_s.value_or(r.total_limit_s.value_or(0.0));
  std::vector<bool> within;
  for (const OutagePiece& p : r.pieces) within.push_back(p.duration <= max_s + slack_s);
  return within;
}

}  // namespace cellfly::core
