#include "cellfly/core/outage_dp/segment_outage.hpp"

#include <algorithm>

#include "cellfly/geometry/exact_coverage.hpp"

namespace cellfly::core::outage_dp {

SegmentOutage SegmentOutage::reversed() const {
  SegmentOutage r = *this;
  std::swap(r.lead, r.trail);
  return r;
}

SegmentOutage segment_outage(const Vec2& p, const Vec2& q, std::span<const Disk> disks) {
  SegmentOutage s;
  if (p == q) return s;
  const geometry::SegmentCoverage c = geometry::exact_segment_coverage(p, q, disks);
  for (const geometry::UncoveredPiece& u : c.uncovered) {
    // The piece's length the way measure_outage_pieces computes it, so that a walk's sums
    // are the ones the measurement of the finished path gives.
    const double length = ((p + u.hi * (q - p)) - (p + u.lo * (q - p))).norm();
    s.total += length;
    if (u.lo_closed && u.hi_closed) {
      s.through = true;
      s.lead = s.trail = length;
    } else if (u.lo_closed) {
      s.lead = length;
    } else if (u.hi_closed) {
      s.trail = length;
    } else {
      s.inner = std::max(s.inner, length);
    }
  }
  return s;
}

bool advance_run(const OutageRun& r, const SegmentOutage& s, double max_piece, double max_total, OutageRun& out) {
  out.total = r.total + s.total;
  if (out.total > max_total) return false;
  if (s.through) {
    out.current = r.current + s.total;
    return out.current <= max_piece;
  }
  if (r.current + s.lead > max_piece || s.inner > max_piece || s.trail > max_piece) return false;
  out.current = s.trail;
  return true;
}

}  // namespace cellfly::core::outage_dp
