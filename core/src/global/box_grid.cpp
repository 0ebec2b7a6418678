#include "cellfly/core/global/box_grid.hpp"

#include <algorithm>
#include <cmath>

namespace cellfly::core::global {

BoxGrid::BoxGrid(const std::vector<std::pair<Vec2, Vec2>>& boxes, double margin) {
  if (boxes.empty()) return;
  Vec2 lo = boxes.front().first;
  Vec2 hi = boxes.front().second;
  double size_sum = 0.0;
  for (const auto& [a, b] : boxes) {
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(b);
    size_sum += std::max(b.x() - a.x(), b.y() - a.y());
  }
  lo -= Vec2(margin, margin);
  hi += Vec2(margin, margin);
  // Buckets about the mean box size, and never many more than boxes.
  const Vec2 extent = hi - lo;
  const auto n = static_cast<double>(boxes.size());
  const double area = std::max(extent.x() * extent.y(), 1e-300);
  bucket_ = std::max({size_sum / n, std::sqrt(area / (2.0 * n)), 1e-9});
  origin_ = lo;
  nx_ = static_cast<long>(std::floor(extent.x() / bucket_)) + 1;
  ny_ = static_cast<long>(std::floor(extent.y() / bucket_)) + 1;
  auto index = [&](double v, double o, long count) {
    return std::clamp(static_cast<long>(std::floor((v - o) / bucket_)), 0L, count - 1);
  };
  offsets_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
  std::vector<int> fill;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t b = 1; b < offsets_.size(); ++b) offsets_[b] += offsets_[b - 1];
      items_.assign(static_cast<std::size_t>(offsets_.back()), -1);
      fill.assign(offsets_.begin(), offsets_.end() - 1);
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto& [a, b] = boxes[i];
      const long x0 = index(a.x() - margin, origin_.x(), nx_);
      const long x1 = index(b.x() + margin, origin_.x(), nx_);
      const long y0 = index(a.y() - margin, origin_.y(), ny_);
      const long y1 = index(b.y() + margin, origin_.y(), ny_);
      for (long y = y0; y <= y1; ++y) {
        for (long x = x0; x <= x1; ++x) {
          const auto bucket = static_cast<std::size_t>(y * nx_ + x);
          if (pass == 0) {
            ++offsets_[bucket + 1];
          } else {
            items_[static_cast<std::size_t>(fill[bucket]++)] = static_cast<int>(i);
          }
        }
      }
    }
  }
}

std::span<const int> BoxGrid::candidates(const Vec2& p) const {
  if (nx_ == 0) return {};
  const long x = static_cast<long>(std::floor((p.x() - origin_.x()) / bucket_));
  const long y = static_cast<long>(std::floor((p.y() - origin_.y()) / bucket_));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return {};  // outside every widened box
  const auto b = static_cast<std::size_t>(y * nx_ + x);
  return {items_.data() + offsets_[b], static_cast<std::size_t>(offsets_[b + 1] - offsets_[b])};
}

}  // namespace cellfly::core::global
