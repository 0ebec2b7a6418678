#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "cellfly/geometry/vec2.hpp"

namespace cellfly::core::global {

using geometry::Vec2;

/// Point location by buckets: a uniform grid over a set of axis-aligned boxes, each bucket
/// listing the boxes that meet it. A query returns the boxes of p's bucket (a superset of
/// those containing p, expanded by the margin given at construction).
class BoxGrid {
 public:
  BoxGrid() = default;
  /// Boxes as (min, max) corners, indexed 0..n-1; `margin` widens each box.
  BoxGrid(const std::vector<std::pair<Vec2, Vec2>>& boxes, double margin);

  [[nodiscard]] std::span<const int> candidates(const Vec2& p) const;
  [[nodiscard]] std::size_t memory_bytes() const { return (offsets_.capacity() + items_.capacity()) * sizeof(int); }

 private:
  Vec2 origin_{0.0, 0.0};
  double bucket_ = 1.0;
  long nx_ = 0;
  long ny_ = 0;
  std::vector<int> offsets_;
  std::vector<int> items_;
};

}  // namespace cellfly::core::global
