#pragma once

#include <span>

#include "cellfly/core/scenario.hpp"

namespace cellfly::core::outage_dp {

/// The pieces of one segment outside the union of the disks, in the terms a walk along a
/// polyline needs: the piece that touches the segment's start (an outage carried over from
/// the previous segment continues into it), the one that touches its end (carried into the
/// next), and the longest of the others. Lengths as measure_outage_pieces computes them.
struct SegmentOutage {
  bool through = false;  ///< no point of the segment is covered: one piece, start to end
  double lead = 0.0;     ///< the piece from the start (0 when the start is covered)
  double trail = 0.0;    ///< the piece to the end (0 when the end is covered)
  double inner = 0.0;    ///< the longest piece touching neither end
  double total = 0.0;    ///< all pieces together

  [[nodiscard]] bool covered() const { return total == 0.0 && !through; }
  /// The same segment walked the other way.
  [[nodiscard]] SegmentOutage reversed() const;
};

/// The outage profile of the segment pq against `disks` (which must include every disk that
/// meets pq), decided exactly by geometry::exact_segment_coverage.
SegmentOutage segment_outage(const Vec2& p, const Vec2& q, std::span<const Disk> disks);

/// The outage state of a walk at a vertex: the length of the outage piece it is in (0 when
/// the vertex is covered) and the length of all outage so far.
struct OutageRun {
  double current = 0.0;
  double total = 0.0;
};

/// The state after walking a segment with profile `s` from state `r`, or false when some
/// piece would exceed `max_piece` or the total would exceed `max_total` (lengths).
bool advance_run(const OutageRun& r, const SegmentOutage& s, double max_piece, double max_total, OutageRun& out);

}  // namespace cellfly::core::outage_dp
