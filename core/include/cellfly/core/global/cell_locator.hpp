#pragma once

#include <vector>

#include "cellfly/geometry/coverage_decomposition.hpp"

namespace cellfly::core::global {

using geometry::Vec2;

/// Point location in a coverage decomposition: a uniform grid of buckets, each listing the
/// cells whose disk meets it, so a query looks at a handful of disks.
class CellLocator {
 public:
  explicit CellLocator(const geometry::CoverageDecomposition& decomposition);

  /// The cells (stations with a cell) whose disk contains p, with the tolerance of
  /// Disk::contains, appended to `out` (cleared first).
  void covering(const Vec2& p, std::vector<int>& out) const;
  /// The cell of least power among those covering p (the power cell containing p), or -1.
  [[nodiscard]] int least_power(const Vec2& p) const;

  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  std::vector<geometry::Disk> disks_;  // all stations' disks (a copy: the locator stands alone)
  Vec2 origin_{0.0, 0.0};
  double bucket_ = 1.0;
  long nx_ = 0;
  long ny_ = 0;
  std::vector<int> offsets_;  // CSR over buckets
  std::vector<int> cells_;
};

}  // namespace cellfly::core::global
