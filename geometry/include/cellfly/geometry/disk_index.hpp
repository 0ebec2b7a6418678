#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry {

/// A uniform grid over a set of disks: each cell lists the disks whose (slightly enlarged)
/// bounding box meets it, so every disk containing a point is listed in that point's cell.
/// Queries on the union of the disks (coverage of a point or of a segment) then touch only
/// the disks near the query. Membership uses the tolerance of tolerance.hpp throughout.
class DiskIndex {
 public:
  explicit DiskIndex(std::vector<Disk> disks);

  [[nodiscard]] const std::vector<Disk>& disks() const { return disks_; }
  [[nodiscard]] std::size_t size() const { return disks_.size(); }
  [[nodiscard]] const Disk& disk(std::size_t i) const { return disks_[i]; }

  /// The disks listed in the cell of p (a superset of those containing p; empty outside the grid).
  [[nodiscard]] std::span<const int> cell_disks(const Vec2& p) const;

  /// Whether some disk contains p.
  [[nodiscard]] bool covers(const Vec2& p) const;
  /// Whether some disk other than `skip_a`, `skip_b` contains p in its interior, by more than
  /// the tolerance (|p - c| < R - slack(R)).
  [[nodiscard]] bool strictly_inside_other(const Vec2& p, int skip_a, int skip_b) const;

  /// Whether the closed segment pq lies in the union within tolerance: every point of it within
  /// slack(R) of some disk (|x - c| <= R + slack(R), as `covers`), so the parameter intervals
  /// of the disks enlarged by their slack cover [0, 1]. Measured across the segment, not along
  /// it: a segment that grazes a circle near an end point rounded a few ulps outside it stays
  /// covered, and disks that overlap within tolerance (disks_overlap) join. Walks the grid
  /// cells along pq and stops at the first uncovered point.
  [[nodiscard]] bool covers_segment(const Vec2& p, const Vec2& q) const;

  /// The disks whose closed interior meets the segment pq, in no particular order.
  [[nodiscard]] std::vector<int> disks_meeting_segment(const Vec2& p, const Vec2& q) const;

  /// Every pair i < j of overlapping disks (tangency counts), sorted.
  [[nodiscard]] std::vector<std::pair<int, int>> overlapping_pairs() const;

 private:
  [[nodiscard]] bool inside_grid(const Vec2& p) const;
  [[nodiscard]] long cell_x(double x) const;
  [[nodiscard]] long cell_y(double y) const;
  [[nodiscard]] std::span<const int> cell(long ix, long iy) const;
  // Calls visit(disks of the cell, s_exit) for the cells crossed by pq, in order along it;
  // s_exit is the parameter at which pq leaves the cell. visit returns false to stop.
  template <class Visit>
  void walk_cells(const Vec2& p, const Vec2& q, Visit&& visit) const;

  std::vector<Disk> disks_;
  Vec2 origin_{0.0, 0.0};
  double cell_size_ = 1.0;
  double max_radius_ = 0.0;
  long nx_ = 0;
  long ny_ = 0;
  std::vector<std::size_t> cell_start_;  // CSR layout: disks of cell c are cell_disks_[start[c]..start[c+1])
  std::vector<int> cell_disks_;
};

}  // namespace cellfly::geometry
