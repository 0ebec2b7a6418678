#include "cellfly/geometry/disk_index.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>

#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::geometry {

namespace {

// Parameter tolerance when joining the intervals of consecutive disks along a segment: rounding
// only. The intervals are those of the disks enlarged by their slack (tolerant_interval), so
// two disks that overlap within tolerance (disks_overlap) already give overlapping intervals.
constexpr double kParamTol = 1e-12;

// The parameters s in [0, 1] where p + s (q - p) lies within slack(R) of the disk: the chord of
// the circle of radius R + slack(R), or nothing. (segment_disk_interval gives the chord of the
// true circle: measured along the segment, the stretch a grazing segment loses to a rounded
// end point is that point's distance from the circle divided by the sine of the grazing angle,
// which for a chord a few centimetres long near a corner at 1e6 m is many slacks.)
std::optional<Interval> tolerant_interval(const Vec2& p, const Vec2& q, const Disk& d) {
  const Vec2 f = q - p;
  const LineCrossing cross = line_crossing(p - d.center, f, f.squaredNorm(), d.radius + slack(d.radius));
  if (!cross.meets) return std::nullopt;
  const Interval out{std::max(0.0, cross.lo), std::min(1.0, cross.hi)};
  if (out.empty()) return std::nullopt;
  return out;
}

// Marks of the disks already seen by the current query, one array per thread so that the
// const queries stay safe to call concurrently.
class SeenMarks {
 public:
  void begin(std::size_t n) {
    if (marks_.size() < n) marks_.resize(n, 0);
    if (++epoch_ == 0) {
      std::fill(marks_.begin(), marks_.end(), 0);
      epoch_ = 1;
    }
  }
  // True the first time `i` is offered during the current query.
  bool first_visit(int i) {
    std::uint32_t& m = marks_[static_cast<std::size_t>(i)];
    if (m == epoch_) return false;
    m = epoch_;
    return true;
  }

 private:
  std::vector<std::uint32_t> marks_;
  std::uint32_t epoch_ = 0;
};

SeenMarks& seen_marks() {
  thread_local SeenMarks marks;
  return marks;
}

double median_radius(const std::vector<Disk>& disks) {
  std::vector<double> r;
  r.reserve(disks.size());
  for (const Disk& d : disks) r.push_back(d.radius);
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  return r[r.size() / 2];
}

}  // namespace

DiskIndex::DiskIndex(std::vector<Disk> disks) : disks_(std::move(disks)) {
  if (disks_.empty()) return;
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const Disk& d : disks_) {
    max_radius_ = std::max(max_radius_, d.radius);
    const double reach = d.radius + slack(d.radius);
    lo = lo.cwiseMin(d.center - Vec2(reach, reach));
    hi = hi.cwiseMax(d.center + Vec2(reach, reach));
  }
  const Vec2 extent = hi - lo;
  const double margin = 1e-9 * std::max({extent.x(), extent.y(), 1.0});
  origin_ = lo - Vec2(margin, margin);
  const Vec2 size = extent + Vec2(2.0 * margin, 2.0 * margin);

  // Cells about one typical disk across; coarser when that would make too many cells.
  cell_size_ = std::max({2.0 * median_radius(disks_), size.x() * 1e-6, size.y() * 1e-6, 1e-9});
  const double max_cells = 4.0 * static_cast<double>(disks_.size()) + 4096.0;
  const double cells = std::ceil(size.x() / cell_size_) * std::ceil(size.y() / cell_size_);
  if (cells > max_cells) cell_size_ *= std::sqrt(cells / max_cells);
  nx_ = std::max(1L, static_cast<long>(std::ceil(size.x() / cell_size_)));
  ny_ = std::max(1L, static_cast<long>(std::ceil(size.y() / cell_size_)));

  // Register each disk in every cell its enlarged bounding box meets (counting pass, then fill).
  const auto n_cells = static_cast<std::size_t>(nx_ * ny_);
  std::vector<std::size_t> count(n_cells + 1, 0);
  auto box = [&](const Disk& d) {
    const double reach = d.radius + slack(d.radius) + margin;
    return std::array<long, 4>{cell_x(d.center.x() - reach), cell_x(d.center.x() + reach), cell_y(d.center.y() - reach),
                               cell_y(d.center.y() + reach)};
  };
  for (const Disk& d : disks_) {
    const auto b = box(d);
    for (long iy = b[2]; iy <= b[3]; ++iy)
      for (long ix = b[0]; ix <= b[1]; ++ix) ++count[static_cast<std::size_t>(iy * nx_ + ix)];
  }
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] = cell_start_[c] + count[c];
  cell_disks_.resize(cell_start_[n_cells]);
  std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < disks_.size(); ++i) {
    const auto b = box(disks_[i]);
    for (long iy = b[2]; iy <= b[3]; ++iy)
      for (long ix = b[0]; ix <= b[1]; ++ix)
        cell_disks_[fill[static_cast<std::size_t>(iy * nx_ + ix)]++] = static_cast<int>(i);
  }
}

long DiskIndex::cell_x(double x) const {
  const double f = std::floor((x - origin_.x()) / cell_size_);
  return static_cast<long>(std::clamp(f, 0.0, static_cast<double>(nx_ - 1)));
}

long DiskIndex::cell_y(double y) const {
  const double f = std::floor((y - origin_.y()) / cell_size_);
  return static_cast<long>(std::clamp(f, 0.0, static_cast<double>(ny_ - 1)));
}

std::span<const int> DiskIndex::cell(long ix, long iy) const {
  const auto c = static_cast<std::size_t>(iy * nx_ + ix);
  return {cell_disks_.data() + cell_start_[c], cell_start_[c + 1] - cell_start_[c]};
}

bool DiskIndex::inside_grid(const Vec2& p) const {
  if (disks_.empty()) return false;
  const Vec2 rel = p - origin_;
  return rel.x() >= 0.0 && rel.y() >= 0.0 && rel.x() <= static_cast<double>(nx_) * cell_size_ &&
         rel.y() <= static_cast<double>(ny_) * cell_size_;
}

std::span<const int> DiskIndex::cell_disks(const Vec2& p) const {
  if (!inside_grid(p)) return {};
  return cell(cell_x(p.x()), cell_y(p.y()));
}

bool DiskIndex::covers(const Vec2& p) const {
  for (int i : cell_disks(p)) {
    if (disks_[static_cast<std::size_t>(i)].contains(p)) return true;
  }
  return false;
}

bool DiskIndex::strictly_inside_other(const Vec2& p, int skip_a, int skip_b) const {
  for (int i : cell_disks(p)) {
    if (i == skip_a || i == skip_b) continue;
    const Disk& d = disks_[static_cast<std::size_t>(i)];
    const double r = d.radius - slack(d.radius);
    if (r > 0.0 && (p - d.center).squaredNorm() < r * r) return true;
  }
  return false;
}

template <class Visit>
void DiskIndex::walk_cells(const Vec2& p, const Vec2& q, Visit&& visit) const {
  if (disks_.empty()) return;
  // Clip the segment to the grid box (Liang-Barsky), then step through the cells
  // (Amanatides-Woo), reporting exits in the parameter of the whole segment.
  const Vec2 d = q - p;
  double s0 = 0.0;
  double s1 = 1.0;
  const Vec2 box_hi = origin_ + Vec2(static_cast<double>(nx_), static_cast<double>(ny_)) * cell_size_;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (p[axis] < origin_[axis] || p[axis] > box_hi[axis]) return;
      continue;
    }
    double a = (origin_[axis] - p[axis]) / d[axis];
    double b = (box_hi[axis] - p[axis]) / d[axis];
    if (a > b) std::swap(a, b);
    s0 = std::max(s0, a);
    s1 = std::min(s1, b);
  }
  if (s0 > s1) return;
  const Vec2 a = p + s0 * d;
  long ix = cell_x(a.x());
  long iy = cell_y(a.y());
  const Vec2 b = p + s1 * d;
  const long end_x = cell_x(b.x());
  const long end_y = cell_y(b.y());
  const long step_x = d.x() > 0.0 ? 1 : -1;
  const long step_y = d.y() > 0.0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  auto next_boundary = [&](long i, long step, int axis) {
    if (d[axis] == 0.0) return inf;
    const double edge = origin_[axis] + static_cast<double>(step > 0 ? i + 1 : i) * cell_size_;
    return (edge - p[axis]) / d[axis];
  };
  const double delta_x = d.x() != 0.0 ? cell_size_ / std::abs(d.x()) : inf;
  const double delta_y = d.y() != 0.0 ? cell_size_ / std::abs(d.y()) : inf;
  double max_x = next_boundary(ix, step_x, 0);
  double max_y = next_boundary(iy, step_y, 1);
  for (long guard = 0; guard <= nx_ + ny_ + 2; ++guard) {
    const bool last = ix == end_x && iy == end_y;
    const double exit = last ? s1 : std::min({max_x, max_y, s1});
    if (!visit(cell(ix, iy), exit) || last) return;
    if (max_x < max_y) {
      ix += step_x;
      max_x += delta_x;
    } else {
      iy += step_y;
      max_y += delta_y;
    }
    if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return;
  }
}

bool DiskIndex::covers_segment(const Vec2& p, const Vec2& q) const {
  if (!inside_grid(p) || !inside_grid(q)) return false;
  if ((q - p).squaredNorm() <= 1e-300) return covers(p);
  SeenMarks& seen = seen_marks();
  seen.begin(disks_.size());
  // Intervals not yet joined to the covered prefix [0, reach], smallest start first.
  std::priority_queue<Interval, std::vector<Interval>,
                      decltype([](const Interval& x, const Interval& y) { return x.lo > y.lo; })>
      pending;
  double reach = 0.0;
  bool covered = false;
  const double tol = kParamTol;
  walk_cells(p, q, [&](std::span<const int> cell_list, double s_exit) {
    for (int i : cell_list) {
      if (!seen.first_visit(i)) continue;
      if (const auto in = tolerant_interval(p, q, disks_[static_cast<std::size_t>(i)])) pending.push(*in);
    }
    while (!pending.empty() && pending.top().lo <= reach + tol) {
      reach = std::max(reach, pending.top().hi);
      pending.pop();
    }
    if (reach >= 1.0 - tol) {
      covered = true;
      return false;
    }
    // Every disk containing a point of pq before s_exit has been seen by now.
    return reach >= s_exit - tol;
  });
  return covered;
}

std::vector<int> DiskIndex::disks_meeting_segment(const Vec2& p, const Vec2& q) const {
  std::vector<int> out;
  SeenMarks& seen = seen_marks();
  seen.begin(disks_.size());
  walk_cells(p, q, [&](std::span<const int> cell_list, double) {
    for (int i : cell_list) {
      if (seen.first_visit(i) && segment_disk_interval(p, q, disks_[static_cast<std::size_t>(i)])) out.push_back(i);
    }
    return true;
  });
  return out;
}

std::vector<std::pair<int, int>> DiskIndex::overlapping_pairs() const {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) {
    const std::span<const int> list(cell_disks_.data() + cell_start_[c], cell_start_[c + 1] - cell_start_[c]);
    for (std::size_t a = 0; a < list.size(); ++a) {
      for (std::size_t b = a + 1; b < list.size(); ++b) {
        const int i = std::min(list[a], list[b]);
        const int j = std::max(list[a], list[b]);
        if (disks_overlap(disks_[static_cast<std::size_t>(i)], disks_[static_cast<std::size_t>(j)]))
          pairs.emplace_back(i, j);
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace cellfly::geometry
