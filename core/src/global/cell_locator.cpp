#include "cellfly/core/global/cell_locator.hpp"

#include <algorithm>
#include <cmath>

namespace cellfly::core::global {

CellLocator::CellLocator(const geometry::CoverageDecomposition& decomposition) : disks_(decomposition.disks) {
  const geometry::CoverageDecomposition* dec = &decomposition;
  const std::size_t n = dec->cell_count();
  Vec2 lo(0.0, 0.0);
  Vec2 hi(0.0, 0.0);
  double rmax = 0.0;
  std::size_t active = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!dec->has_cell[i]) continue;
    const geometry::Disk& d = dec->disks[i];
    const Vec2 r(d.radius, d.radius);
    lo = active == 0 ? Vec2(d.center - r) : Vec2(lo.cwiseMin(d.center - r));
    hi = active == 0 ? Vec2(d.center + r) : Vec2(hi.cwiseMax(d.center + r));
    rmax = std::max(rmax, d.radius);
    ++active;
  }
  if (active == 0) return;
  // Buckets about one disk across, but never more than about 4 per cell.
  const Vec2 extent = hi - lo;
  const double area = std::max(extent.x() * extent.y(), 1e-300);
  bucket_ = std::max({2.0 * rmax, std::sqrt(area / (4.0 * static_cast<double>(active))), 1e-9});
  origin_ = lo;
  nx_ = static_cast<long>(std::floor(extent.x() / bucket_)) + 1;
  ny_ = static_cast<long>(std::floor(extent.y() / bucket_)) + 1;
  const double slack_r = geometry::slack(rmax);
  auto range = [&](const geometry::Disk& d, long& x0, long& x1, long& y0, long& y1) {
    const double r = d.radius + slack_r;
    x0 = std::clamp(static_cast<long>(std::floor((d.center.x() - r - origin_.x()) / bucket_)), 0L, nx_ - 1);
    x1 = std::clamp(static_cast<long>(std::floor((d.center.x() + r - origin_.x()) / bucket_)), 0L, nx_ - 1);
    y0 = std::clamp(static_cast<long>(std::floor((d.center.y() - r - origin_.y()) / bucket_)), 0L, ny_ - 1);
    y1 = std::clamp(static_cast<long>(std::floor((d.center.y() + r - origin_.y()) / bucket_)), 0L, ny_ - 1);
  };
  offsets_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (std::size_t b = 1; b < offsets_.size(); ++b) offsets_[b] += offsets_[b - 1];
      cells_.assign(static_cast<std::size_t>(offsets_.back()), -1);
      fill.assign(offsets_.begin(), offsets_.end() - 1);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!dec->has_cell[i]) continue;
      long x0, x1, y0, y1;
      range(dec->disks[i], x0, x1, y0, y1);
      for (long y = y0; y <= y1; ++y) {
        for (long x = x0; x <= x1; ++x) {
          const auto b = static_cast<std::size_t>(y * nx_ + x);
          if (pass == 0) {
            ++offsets_[b + 1];
          } else {
            cells_[static_cast<std::size_t>(fill[b]++)] = static_cast<int>(i);
          }
        }
      }
    }
  }
}

void CellLocator::covering(const Vec2& p, std::vector<int>& out) const {
  out.clear();
  if (nx_ == 0) return;
  const long x = static_cast<long>(std::floor((p.x() - origin_.x()) / bucket_));
  const long y = static_cast<long>(std::floor((p.y() - origin_.y()) / bucket_));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) {
    // Outside the grid: only a point within tolerance of an extreme disk can be covered.
    const long cx = std::clamp(x, 0L, nx_ - 1);
    const long cy = std::clamp(y, 0L, ny_ - 1);
    if (std::abs(cx - x) > 1 || std::abs(cy - y) > 1) return;
    const auto b = static_cast<std::size_t>(cy * nx_ + cx);
    for (int k = offsets_[b]; k < offsets_[b + 1]; ++k) {
      const int c = cells_[static_cast<std::size_t>(k)];
      if (disks_[static_cast<std::size_t>(c)].contains(p)) out.push_back(c);
    }
    return;
  }
  const auto b = static_cast<std::size_t>(y * nx_ + x);
  for (int k = offsets_[b]; k < offsets_[b + 1]; ++k) {
    const int c = cells_[static_cast<std::size_t>(k)];
    if (disks_[static_cast<std::size_t>(c)].contains(p)) out.push_back(c);
  }
}

int CellLocator::least_power(const Vec2& p) const {
  std::vector<int> cover;
  covering(p, cover);
  int best = -1;
  double best_power = 0.0;
  for (int c : cover) {
    const geometry::Disk& d = disks_[static_cast<std::size_t>(c)];
    const double pw = (p - d.center).squaredNorm() - d.radius * d.radius;
    if (best < 0 || pw < best_power) {
      best = c;
      best_power = pw;
    }
  }
  return best;
}

std::size_t CellLocator::memory_bytes() const { return (offsets_.capacity() + cells_.capacity()) * sizeof(int) + disks_.capacity() * sizeof(geometry::Disk); }

}  // namespace cellfly::core::global
