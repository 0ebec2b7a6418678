#include "cellfly/core/path_cover.hpp"

#include <algorithm>

#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::core {

namespace {

struct Piece {
  double lo;
  double hi;
  int station;
};

// Each station's coverage of the polyline as maximal arc-length intervals.
std::vector<Piece> coverage_pieces(const Scenario& sc, const std::vector<Vec2>& polyline, double eps) {
  std::vector<Piece> pieces;
  for (std::size_t b = 0; b < sc.stations.size(); ++b) {
    const geometry::Disk disk = sc.disk(b);
    double offset = 0.0;
    bool open = false;
    for (std::size_t j = 0; j + 1 < polyline.size(); ++j) {
      const Vec2& p = polyline[j];
      const Vec2& q = polyline[j + 1];
      const double len = (q - p).norm();
      if (auto in = geometry::segment_disk_interval(p, q, disk)) {
        const double lo = offset + in->lo * len;
        const double hi = offset + in->hi * len;
        if (open && lo <= pieces.back().hi + eps) {
          pieces.back().hi = std::max(pieces.back().hi, hi);
        } else {
          pieces.push_back({lo, hi, static_cast<int>(b)});
        }
        open = true;
      } else {
        open = false;
      }
      offset += len;
    }
  }
  return pieces;
}

}  // namespace

std::vector<int> fewest_stations_along(const Scenario& scenario, const std::vector<Vec2>& polyline) {
  if (polyline.empty() || scenario.stations.empty()) return {};
  std::vector<Vec2> path = polyline;
  if (path.size() == 1) path.push_back(path.front());
  double total = 0.0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) total += (path[j + 1] - path[j]).norm();
  const double eps = 1e-9 * std::max(1.0, total);
  const std::vector<Piece> pieces = coverage_pieces(scenario, path, eps);

  std::vector<int> sequence;
  double reached = 0.0;
  while (true) {
    const Piece* next = nullptr;
    for (const Piece& piece : pieces) {
      if (piece.lo <= reached + eps && (next == nullptr || piece.hi > next->hi)) next = &piece;
    }
    if (next == nullptr || (!sequence.empty() && next->hi <= reached + eps && reached < total - eps)) return {};
    sequence.push_back(next->station);
    reached = next->hi;
    if (reached >= total - eps) return sequence;
  }
}

}  // namespace cellfly::core
