#include "power_walk.hpp"

#include <cmath>
#include <limits>

#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::core::global::detail {

int entering_cell(const geometry::CoverageDecomposition& dec, const std::vector<int>& candidates, const Vec2& p,
                  const Vec2& q, double tol) {
  int best = -1;
  double best_power = 0.0;
  double best_rate = 0.0;
  for (int c : candidates) {
    const double pw = dec.power(c, p);
    const double rate = 2.0 * (p - dec.disks[static_cast<std::size_t>(c)].center).dot(q - p);
    const double tie = 2.0 * tol * dec.disks[static_cast<std::size_t>(c)].radius;
    if (best < 0 || pw < best_power - tie || (std::abs(pw - best_power) <= tie && rate < best_rate)) {
      best = c;
      best_power = pw;
      best_rate = rate;
    }
  }
  return best;
}

bool walk_leg(const geometry::CoverageDecomposition& dec, int cell, const Vec2& p, const Vec2& q, double tol,
              LegCells& out) {
  out.cells.assign(1, cell);
  out.crossings.clear();
  const Vec2 d = q - p;
  const double len = d.norm();
  if (len <= tol) return true;
  const double eps_t = tol / len;
  double t = 0.0;
  // Each step enters a new cell further along; a straight leg meets each cell once.
  for (std::size_t guard = 0; guard <= dec.cell_count() + 2; ++guard) {
    const geometry::Disk& disk = dec.disks[static_cast<std::size_t>(cell)];
    double best_t = std::numeric_limits<double>::infinity();
    double best_rate = 0.0;
    int best = -1;
    int best_portal = -1;
    for (int k : dec.portals_of(cell)) {
      const int other = dec.portals[static_cast<std::size_t>(k)].other(cell);
      const geometry::Disk& od = dec.disks[static_cast<std::size_t>(other)];
      // phi(t) = power to this cell - power to the other: linear along the leg, the other cell
      // wins where it turns positive.
      const double rate = 2.0 * d.dot(od.center - disk.center);
      if (rate <= 0.0) continue;
      const double phi0 = dec.power(cell, p) - dec.power(other, p);
      const double tk = std::max(-phi0 / rate, t);
      if (tk < best_t - eps_t || (tk <= best_t + eps_t && rate > best_rate)) {
        best_t = std::min(tk, best_t);
        best_rate = rate;
        best = other;
        best_portal = k;
      }
    }
    // Where the leg leaves this cell's disk.
    const auto inside = geometry::segment_disk_interval(p, q, disk);
    const double disk_end = inside ? inside->hi : t;
    if (best < 0 || best_t >= 1.0 - eps_t) return disk_end >= 1.0 - eps_t;
    if (disk_end < best_t - eps_t) return false;
    const Vec2 x = p + best_t * d;
    const geometry::Portal& portal = dec.portals[static_cast<std::size_t>(best_portal)];
    if (geometry::point_segment_distance(x, portal.end0, portal.end1) > tol) return false;
    out.cells.push_back(best);
    out.crossings.push_back(x);
    cell = best;
    t = best_t;
  }
  return false;
}

}  // namespace cellfly::core::global::detail
