#include "cellfly/core/path_association.hpp"

#include <limits>
#include <stdexcept>

namespace cellfly::core {

namespace {

using geometry::Disk;

struct Run {
  int station;
  Vec2 entry;
};

// Along p + s (q - p), the power distance to disk k is |q - p|^2 s^2 + beta_k s + alpha_k; the
// quadratic term is common to every disk, so the nearest station follows the lower envelope
// of the lines alpha_k + beta_k s.
struct Line {
  int station;
  double alpha;
  double beta;
  double scale;  // magnitude of the terms, for tie tolerances
};

Line line_for(const Disk& d, int station, const Vec2& p, const Vec2& q) {
  const Vec2 m = p - d.center;
  const double r2 = d.radius * d.radius;
  return {station, m.squaredNorm() - r2, 2.0 * (q - p).dot(m), m.squaredNorm() + r2};
}

bool nearly_equal(double a, double b, double scale) { return std::abs(a - b) <= 1e-10 * scale; }

// The station nearest at s = 0 leaving towards q: least alpha, ties by least beta.
std::size_t first_nearest(const std::vector<Line>& lines) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const Line& a = lines[k];
    const Line& b = lines[best];
    if (nearly_equal(a.alpha, b.alpha, a.scale + b.scale) ? a.beta < b.beta : a.alpha < b.alpha) best = k;
  }
  return best;
}

void walk_segment(const geometry::DiskIndex& index, const Vec2& p, const Vec2& q, std::vector<Run>& runs) {
  std::vector<Line> lines;
  for (int k : index.disks_meeting_segment(p, q))
    lines.push_back(line_for(index.disk(static_cast<std::size_t>(k)), k, p, q));
  if (lines.empty()) throw std::invalid_argument("associate_nearest_stations: the path leaves the coverage");
  std::size_t cur = first_nearest(lines);
  double s = 0.0;
  auto add = [&](std::size_t k, double at) {
    if (runs.empty() || runs.back().station != lines[k].station) {
      runs.push_back({lines[k].station, at == 0.0 ? p : Vec2(p + at * (q - p))});
    }
  };
  add(cur, 0.0);
  // Each switch strictly lowers the slope, so there are fewer switches than lines.
  for (std::size_t guard = 0; guard < lines.size(); ++guard) {
    const Line& c = lines[cur];
    double best_s = std::numeric_limits<double>::infinity();
    std::size_t best = cur;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const Line& l = lines[k];
      const double drop = c.beta - l.beta;
      if (!(drop > 1e-14 * (std::abs(c.beta) + std::abs(l.beta)))) continue;
      const double at = std::max(s, (l.alpha - c.alpha) / drop);
      if (at < best_s || (at == best_s && l.beta < lines[best].beta)) {
        best_s = at;
        best = k;
      }
    }
    if (best == cur || best_s >= 1.0) break;
    cur = best;
    s = best_s;
    add(cur, s);
  }
}

// Drops the stretch between two visits of one station (a chord inside its disk replaces it).
void remove_revisits(std::vector<Run>& runs) {
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (std::size_t j = runs.size(); j-- > i + 1;) {
      if (runs[j].station == runs[i].station) {
        runs.erase(runs.begin() + static_cast<std::ptrdiff_t>(i + 1),
                   runs.begin() + static_cast<std::ptrdiff_t>(j + 1));
        break;
      }
    }
  }
}

}  // namespace

AssociatedPath associate_nearest_stations(const geometry::DiskIndex& index, const std::vector<Vec2>& polyline) {
  if (polyline.empty()) throw std::invalid_argument("associate_nearest_stations: empty path");
  std::vector<Run> runs;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    if ((polyline[i] - polyline[i - 1]).squaredNorm() == 0.0) continue;
    walk_segment(index, polyline[i - 1], polyline[i], runs);
  }
  if (runs.empty()) {
    // Zero length: the station nearest to the point itself.
    const Vec2& p = polyline.front();
    std::vector<Line> lines;
    for (int k : index.cell_disks(p)) {
      if (index.disk(static_cast<std::size_t>(k)).contains(p))
        lines.push_back(line_for(index.disk(static_cast<std::size_t>(k)), k, p, p));
    }
    if (lines.empty()) throw std::invalid_argument("associate_nearest_stations: the point is not covered");
    runs.push_back({lines[first_nearest(lines)].station, p});
  }
  remove_revisits(runs);
  AssociatedPath out;
  out.points.push_back(polyline.front());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out.sequence.push_back(runs[i].station);
    if (i > 0) out.points.push_back(runs[i].entry);
  }
  out.points.push_back(polyline.back());
  return out;
}

}  // namespace cellfly::core
