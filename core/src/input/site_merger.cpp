#include "site_merger.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cellfly::core {

namespace {

constexpr double kEarthRadius = 6'371'008.8;  // m, the mean radius of WGS84
constexpr double kDegree = std::numbers::pi / 180.0;

// The longitude difference b - a in (-180, 180].
double longitude_step(double a, double b) {
  double d = b - a;
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

}  // namespace

std::uint64_t SiteMerger::pack(std::int64_t gx, std::int64_t gy, std::int64_t gz) {
  constexpr std::int64_t kOffset = 1 << 20;  // |coordinate| / spacing < 6.4e6 / 8 < 2^20
  return static_cast<std::uint64_t>(gx + kOffset) << 42 | static_cast<std::uint64_t>(gy + kOffset) << 21 |
         static_cast<std::uint64_t>(gz + kOffset);
}

std::uint32_t SiteMerger::first_in(std::uint64_t cell) const {
  return grid_.find(FlatIndexSet::mix(cell), [&](std::uint32_t f) { return founders_[f].cell == cell; });
}

// A grid of at least 8 m (21 bits per axis): with distance 0 only identical positions merge,
// and those share a grid cell.
SiteMerger::SiteMerger(double distance) : distance_(distance), cell_(std::max(2.0 * distance, 8.0)) {}

void SiteMerger::add(std::string id, Vec2 lonlat, std::uint32_t range) {
  const double lon = lonlat.x() * kDegree;
  const double lat = lonlat.y() * kDegree;
  const double x = kEarthRadius * std::cos(lat) * std::cos(lon);
  const double y = kEarthRadius * std::cos(lat) * std::sin(lon);
  const double z = kEarthRadius * std::sin(lat);
  auto grid = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell_)); };
  const std::uint64_t key = pack(grid(x), grid(y), grid(z));
  // The nearest founder within distance_ (chord; the arc is longer by 1e-8 relative at 1 km),
  // in the grid cells that the cube of half-side distance_ around the cell meets: at most two
  // per axis, as the grid's spacing is at least 2 distance_.
  auto span = [&](double v) { return std::pair{grid(v - distance_), grid(v + distance_)}; };
  const auto [x0, x1] = span(x);
  const auto [y0, y1] = span(y);
  const auto [z0, z1] = span(z);
  std::uint32_t best = kNone;
  double best_d2 = distance_ * distance_;
  for (std::int64_t gx = x0; gx <= x1; ++gx) {
    for (std::int64_t gy = y0; gy <= y1; ++gy) {
      for (std::int64_t gz = z0; gz <= z1; ++gz) {
        for (std::uint32_t f = first_in(pack(gx, gy, gz)); f != kNone; f = founders_[f].next) {
          const Founder& o = founders_[f];
          const double d2 = (o.x - x) * (o.x - x) + (o.y - y) * (o.y - y) + (o.z - z) * (o.z - z);
          if (d2 <= best_d2 && (best == kNone || d2 < best_d2 || f < best)) {
            best = f;
            best_d2 = d2;
          }
        }
      }
    }
  }
  if (best != kNone) {
    Founder& o = founders_[best];
    o.offset_sum += Vec2(longitude_step(o.lonlat.x(), lonlat.x()), lonlat.y() - o.lonlat.y());
    CellSite& site = sites_[best];
    ++site.cells;
    site.max_range_m = std::max(site.max_range_m, range);
    return;
  }
  const auto index = static_cast<std::uint32_t>(sites_.size());
  // A new founder heads its grid cell's list: it replaces the old head in the set.
  const std::uint32_t head = first_in(key);
  founders_.push_back({x, y, z, key, lonlat, Vec2(0.0, 0.0), head});
  if (head == kNone) {
    grid_.insert(FlatIndexSet::mix(key), index);
  } else {
    grid_.replace(FlatIndexSet::mix(key), head, index);
  }
  sites_.push_back({std::move(id), lonlat, 1, range});
}

std::vector<CellSite> SiteMerger::take_sites() {
  for (std::size_t i = 0; i < sites_.size(); ++i) {
    CellSite& site = sites_[i];
    if (site.cells == 1) continue;  // exactly the cell's position
    const Founder& o = founders_[i];
    const Vec2 mean = o.offset_sum / static_cast<double>(site.cells);
    double lon = o.lonlat.x() + mean.x();
    if (lon > 180.0) lon -= 360.0;
    if (lon < -180.0) lon += 360.0;
    site.lonlat = {lon, o.lonlat.y() + mean.y()};
  }
  grid_ = {};
  founders_.clear();
  return std::move(sites_);
}

}  // namespace cellfly::core
