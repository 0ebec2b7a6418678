#pragma once

#include <optional>
#include <span>
#include <vector>

#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry {

/// Whether p lies in the closed disk |p - c| <= r, decided exactly on the given doubles (taken
/// as rationals): no tolerance. Interval arithmetic first, exact rationals where it cannot decide.
bool in_closed_disk_exactly(const Vec2& p, const Disk& d);

/// A maximal stretch of a segment p + t (q - p) that no disk covers. The parameters are
/// approximations (double) of the exact ends, which are roots of quadratics: where a piece ends
/// inside the segment, its end point is on a circle and covered, so the piece is open there;
/// it is closed only at t = 0 or t = 1 when that end point itself is uncovered.
struct UncoveredPiece {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_closed = false;  ///< lo == 0 and the point p is uncovered
  bool hi_closed = false;  ///< hi == 1 and the point q is uncovered
  /// A rigorous upper bound (directed rounding) on the largest distance of a point of the piece
  /// from the union of the disks given; +inf when no disk was given.
  double max_violation_m = 0.0;
};

/// The exact answer to: does the closed segment pq lie in the union of the closed disks?
struct SegmentCoverage {
  bool covered = false;                   ///< exact
  std::vector<UncoveredPiece> uncovered;  ///< in order along pq; empty exactly when covered
  /// The parameter where pq first leaves the union (the infimum of the uncovered set: 0 when p
  /// is uncovered, else a point on a circle): approximate. None when covered.
  std::optional<double> first_uncovered;
  double uncovered_length = 0.0;  ///< sum of the pieces' lengths (approximate, double)
  double max_violation_m = 0.0;   ///< the largest of the pieces' bounds (rigorous upper bound), 0 when covered
};

/// Decides exactly whether the closed segment pq (double end points, taken as exact rationals)
/// lies in the union of the closed disks (double centres and radii, exact), with no tolerance:
/// the parameters where pq enters and leaves each disk are roots of quadratics with rational
/// coefficients, compared with interval arithmetic first and exact real arithmetic (CORE::Expr)
/// where the intervals overlap. `disks` must include every disk that meets pq (others are
/// dropped exactly); a zero-length segment asks whether p is covered.
SegmentCoverage exact_segment_coverage(const Vec2& p, const Vec2& q, std::span<const Disk> disks);

}  // namespace cellfly::geometry
