#include "antimeridian_split.hpp"

#include <algorithm>
#include <cmath>

namespace cellfly::core {

namespace {

// `lon` moved by a multiple of 360 degrees to within 180 of `reference`.
double unwrapped(double lon, double reference) {
  while (lon - reference > 180.0) lon -= 360.0;
  while (lon - reference < -180.0) lon += 360.0;
  return lon;
}

// The point where the segment a -> b crosses the meridian `lon` (a and b on either side of it).
Vec2 crossing(const Vec2& a, const Vec2& b, double lon) {
  const double f = (lon - a.x()) / (b.x() - a.x());
  return Vec2(lon, a.y() + f * (b.y() - a.y()));
}

// The part of the (unwrapped) closed ring on one side of the meridian `lon`: west keeps
// x <= lon, east x >= lon (Sutherland-Hodgman against one line), closed again.
std::vector<Vec2> clipped(const std::vector<Vec2>& ring, double lon, bool west) {
  auto inside = [&](const Vec2& p) { return west ? p.x() <= lon : p.x() >= lon; };
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[i + 1];
    if (inside(a)) out.push_back(a);
    if (inside(a) != inside(b) && a.x() != lon && b.x() != lon) out.push_back(crossing(a, b, lon));
  }
  if (!out.empty()) out.push_back(out.front());
  return out;
}

}  // namespace

std::vector<std::vector<Vec2>> split_line_at_antimeridian(const std::vector<Vec2>& lonlat) {
  std::vector<std::vector<Vec2>> pieces;
  if (lonlat.empty()) return pieces;
  pieces.push_back({lonlat.front()});
  for (std::size_t i = 1; i < lonlat.size(); ++i) {
    const Vec2& a = lonlat[i - 1];
    const Vec2& b = lonlat[i];
    if (std::abs(b.x() - a.x()) > 180.0) {
      const double edge = a.x() > 0.0 ? 180.0 : -180.0;
      const Vec2 cut = crossing(a, Vec2(unwrapped(b.x(), a.x()), b.y()), edge);
      pieces.back().push_back(cut);
      pieces.push_back({Vec2(-edge, cut.y())});
    }
    pieces.back().push_back(b);
  }
  return pieces;
}

std::vector<std::vector<Vec2>> split_ring_at_antimeridian(const std::vector<Vec2>& ring) {
  if (ring.size() < 4) return {ring};
  std::vector<Vec2> flat{ring.front()};  // the ring with continuous longitudes
  for (std::size_t i = 1; i < ring.size(); ++i) flat.emplace_back(unwrapped(ring[i].x(), flat.back().x()), ring[i].y());
  if (flat.back().x() != flat.front().x()) return {ring};  // winds around a pole
  const auto [lo, hi] =
      std::minmax_element(flat.begin(), flat.end(), [](const Vec2& p, const Vec2& q) { return p.x() < q.x(); });
  double edge = 0.0;
  if (hi->x() > 180.0) {
    edge = 180.0;
  } else if (lo->x() < -180.0) {
    edge = -180.0;
  } else {
    return {ring};
  }
  std::vector<Vec2> west = clipped(flat, edge, true);
  std::vector<Vec2> east = clipped(flat, edge, false);
  // The side beyond +-180 goes back into [-180, 180].
  for (Vec2& p : edge > 0.0 ? east : west) p.x() += edge > 0.0 ? -360.0 : 360.0;
  std::vector<std::vector<Vec2>> parts;
  for (auto* part : {&west, &east}) {
    if (part->size() >= 4) parts.push_back(std::move(*part));
  }
  return parts;
}

}  // namespace cellfly::core
