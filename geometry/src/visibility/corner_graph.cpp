#include "cellfly/geometry/corner_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "cellfly/geometry/cell_sides.hpp"
#include "cellfly/geometry/huge_pages.hpp"
#include "cellfly/geometry/parameter_clip.hpp"
#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::geometry {

namespace {

CornerWedge wedge_at(const Vec2& corner, const Vec2& centre_a, const Vec2& centre_b) {
  const Vec2 a = centre_a - corner;
  const Vec2 b = centre_b - corner;
  if (a.norm() == 0.0 || b.norm() == 0.0) return {};
  const Vec2 ua = a.normalized();
  const Vec2 ub = b.normalized();
  if (std::abs(cross(ua, ub)) < 1e-9) return {};  // tangent circles: a pinch point
  Vec2 ra(-ua.y(), ua.x());
  if (ra.dot(ub) > 0.0) ra = -ra;
  Vec2 rb(-ub.y(), ub.x());
  if (rb.dot(ua) > 0.0) rb = -rb;
  return {ra, rb};
}

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The angle counterclockwise from the wedge ray where a corner's covered directions begin (that
// ray's angle, or NaN where the wedge is not known).
float free_angle_of(const CornerWedge& w) {
  if (w.ray_a.squaredNorm() == 0.0) return std::numeric_limits<float>::quiet_NaN();
  // The wedge is the cone of less than pi between the rays; the covered directions go on
  // counterclockwise from whichever ray ends it.
  const Vec2& from = cross(w.ray_a, w.ray_b) > 0.0 ? w.ray_b : w.ray_a;
  return static_cast<float>(std::atan2(from.y(), from.x()));
}

// The angle `direction` (from the x axis) counterclockwise from `base` (NaN: from the x axis),
// in [0, 2 pi); within twice the turn margin below 2 pi it is taken as 0 (a direction along the
// ray itself).
float angle_from(double direction, float base) {
  double a = direction - (std::isnan(base) ? 0.0 : static_cast<double>(base));
  a -= kTwoPi * std::floor(a / kTwoPi);
  if (!std::isnan(base) && a > kTwoPi - 2.0 * CornerGraph::kTurnMargin) a = 0.0;
  return static_cast<float>(a);
}

// Compressed rows of directed segments from (from, to) pairs, in the order of the pairs; for
// the search's edges (`both_ways`: each pair also the other way) with their angles, each row
// sorted by them. (End edges serve only the landmarks' last legs, in any order.)
void rows_of(const CornerGraph& g, const std::vector<std::pair<int, int>>& pairs, bool both_ways,
             std::vector<int>& offsets, std::vector<CornerEdge>& edges) {
  const std::vector<Vec2>& corners = g.corners;
  const std::size_t n = corners.size();
  offsets.assign(n + 1, 0);
  for (const auto& [a, b] : pairs) {
    ++offsets[static_cast<std::size_t>(a) + 1];
    if (both_ways) ++offsets[static_cast<std::size_t>(b) + 1];
  }
  for (std::size_t v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  reserve_in_huge_pages(edges, static_cast<std::size_t>(offsets[n]));
  edges.resize(static_cast<std::size_t>(offsets[n]));
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (const auto& [a, b] : pairs) {
    const Vec2 d = corners[static_cast<std::size_t>(b)] - corners[static_cast<std::size_t>(a)];
    const double len = d.norm();
    if (!both_ways) {
      edges[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = {b, 0.0F, len};
      continue;
    }
    const double direction = std::atan2(d.y(), d.x());
    edges[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = {
        b, angle_from(direction, g.free_angle[static_cast<std::size_t>(a)]), len};
    edges[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = {
        a, angle_from(direction + std::numbers::pi, g.free_angle[static_cast<std::size_t>(b)]), len};
  }
  if (!both_ways) return;
  for (std::size_t v = 0; v < n; ++v) {
    std::sort(edges.begin() + offsets[v], edges.begin() + offsets[v + 1], [](const CornerEdge& x, const CornerEdge& y) {
      return x.angle < y.angle || (x.angle == y.angle && x.to < y.to);
    });
  }
}

}  // namespace

std::span<const CornerEdge> CornerGraph::onward_edges(int c, float arrival) const {
  return onward_run(edges_of(c), free_angle[static_cast<std::size_t>(c)], arrival);
}

void visible_corners(const CornerGraph& graph, const Vec2& p, std::span<const int> cells, double tol,
                     VisibilityScratch& scratch, std::vector<int>& out, bool upper_half) {
  scratch.prepare(graph.corner_count());
  if (++scratch.stamp == 0) {
    std::fill(scratch.seen.begin(), scratch.seen.end(), 0U);
    scratch.stamp = 1;
  }
  auto mark = [&](int c) {
    if (c < 0 || scratch.seen[static_cast<std::size_t>(c)] == scratch.stamp) return;
    scratch.seen[static_cast<std::size_t>(c)] = scratch.stamp;
    out.push_back(c);
  };
  const CellSides& sides = graph.sides;
  auto& stack = scratch.stack;
  stack.clear();
  // The start cells are convex and hold p: all of each is seen. (A side through p has its
  // cell across among them too, by the contract on `cells`, so it starts no cone.)
  for (int cell : cells) {
    for (const CellSide& q : sides.of(cell)) {
      if (!upper_half || q.end0.y() >= p.y()) mark(q.corner0);
      if (!upper_half || q.end1.y() >= p.y()) mark(q.corner1);
      if (std::find(cells.begin(), cells.end(), q.next) != cells.end()) continue;
      double lo = 0.0;
      double hi = 1.0;
      if (upper_half) keep_non_negative(lo, hi, q.end0.y() - p.y(), q.end1.y() - p.y());
      if (lo < hi) stack.push_back({q.point(lo), q.point(hi), q.twin, q.next_begin, q.next_sides});
    }
  }
  while (!stack.empty()) {
    const VisibilityScratch::Cone n = stack.back();
    stack.pop_back();
    ++scratch.steps;
    const Vec2 da = n.a - p;
    const Vec2 db = n.b - p;
    const double c = cross(da, db);
    const double na = da.norm();
    const double nb = db.norm();
    if (std::abs(c) <= tol * std::max(na, nb)) continue;  // seen edge-on: a ray
    const Vec2 dr = c > 0.0 ? da : db;                    // the cone's right and left rays
    const Vec2 dl = c > 0.0 ? db : da;
    const double eps_r = tol * (c > 0.0 ? na : nb);
    const double eps_l = tol * (c > 0.0 ? nb : na);
    const auto first = static_cast<std::size_t>(n.begin);
    const auto last = first + static_cast<std::size_t>(n.count);
    for (std::size_t j = first; j < last; ++j) {
      if (j == static_cast<std::size_t>(n.twin)) continue;
      const CellSide& q = sides.sides[j];
      const Vec2 e0 = q.end0 - p;
      const Vec2 e1 = q.end1 - p;
      const double r0 = cross(dr, e0);
      const double r1 = cross(dr, e1);
      if (r0 < -eps_r && r1 < -eps_r) continue;  // wholly right of the cone: nothing seen, no cone
      const double l0 = cross(dl, e0);
      const double l1 = cross(dl, e1);
      if (l0 > eps_l && l1 > eps_l) continue;  // wholly left of it
      // Corners on the cone's edges (within tolerance) are seen: the ray grazes them.
      if (r0 >= -eps_r && l0 <= eps_l) mark(q.corner0);
      if (r1 >= -eps_r && l1 <= eps_l) mark(q.corner1);
      if (q.next_sides <= 1) continue;  // a dead end: its corners are q's ends
      double lo = 0.0;
      double hi = 1.0;
      keep_non_negative(lo, hi, r0, r1);
      keep_non_negative(lo, hi, -l0, -l1);
      if (lo < hi && (hi - lo) * q.length > tol)
        stack.push_back({q.point(lo), q.point(hi), q.twin, q.next_begin, q.next_sides});
    }
  }
}

void cells_at_corner(const CoverageDecomposition& dec, const CornerGraph& graph, int c, double tol,
                     std::vector<int>& cells) {
  const Portal& own = dec.portals[static_cast<std::size_t>(graph.portal_of[static_cast<std::size_t>(c)])];
  cells.assign({own.cell_a, own.cell_b});
  // add_cells_through, over the cells' sides: the same portals in the same order, laid out
  // cell by cell in Z-order (the decomposition's portals of consecutive corners are scattered).
  const Vec2& p = graph.corners[static_cast<std::size_t>(c)];
  // Far outside a side's bounding box, the side is farther than tol (most are).
  const double far = 2.0 * tol;
  auto outside_box = [&](const CellSide& q) {
    return p.x() < std::min(q.end0.x(), q.end1.x()) - far || p.x() > std::max(q.end0.x(), q.end1.x()) + far ||
           p.y() < std::min(q.end0.y(), q.end1.y()) - far || p.y() > std::max(q.end0.y(), q.end1.y()) + far;
  };
  for (std::size_t k = 0; k < cells.size(); ++k) {
    for (const CellSide& q : graph.sides.of(cells[k])) {
      if (outside_box(q) || point_segment_distance(p, q.end0, q.end1) > tol) continue;
      if (std::find(cells.begin(), cells.end(), q.next) == cells.end()) cells.push_back(q.next);
    }
  }
}

void visible_from_corner(const CoverageDecomposition& dec, const CornerGraph& graph, int c, double tol,
                         VisibilityScratch& scratch, std::vector<int>& out) {
  const Vec2& p = graph.corners[static_cast<std::size_t>(c)];
  cells_at_corner(dec, graph, c, tol, scratch.cells);
  const std::size_t first = out.size();
  visible_corners(graph, p, scratch.cells, tol, scratch, out);
  out.erase(std::remove(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), c), out.end());
}

std::optional<CornerGraph> build_corner_graph(const CoverageDecomposition& dec, double tol,
                                              const CornerGraphOptions& options) {
  CornerGraph g;
  // Corners numbered cell by cell in Z-order, so that the sweeps of consecutive corners, and
  // the corners they mark, are near in memory.
  std::vector<int> corner_of_end(2 * dec.portals.size(), -1);
  for (int cell : cells_in_z_order(dec)) {
    for (int pi : dec.portals_of(cell)) {
      const auto k = static_cast<std::size_t>(pi);
      const Portal& p = dec.portals[k];
      for (int end = 0; end < 2; ++end) {
        if (!(end == 0 ? p.corner0 : p.corner1) || corner_of_end[2 * k + static_cast<std::size_t>(end)] >= 0) continue;
        const Vec2 at = end == 0 ? p.end0 : p.end1;
        corner_of_end[2 * k + static_cast<std::size_t>(end)] = static_cast<int>(g.corners.size());
        g.corners.push_back(at);
        g.wedges.push_back(wedge_at(at, dec.disks[static_cast<std::size_t>(p.cell_a)].center,
                                    dec.disks[static_cast<std::size_t>(p.cell_b)].center));
        g.portal_of.push_back(pi);
      }
    }
  }
  g.sides = cell_sides(dec, corner_of_end);
  const std::size_t n = g.corners.size();
  g.more_cells.assign(n, 0);
  // The budget is checked as the sweeps go (with a start-up allowance), so that open coverage
  // is given up after a few of its corners.
  const double allowance = options.max_steps_per_corner * 1000.0;
  // Each visible pair once, from its lower end (lexicographically by y, then x), unless every
  // corner sweeps all round.
  std::vector<std::pair<int, int>> pairs;
  std::vector<std::pair<int, int>> end_pairs;  // (the taut end, the other)
  // Reserved generously (untouched pages cost nothing): uniform coverage at L = 100,000 has
  // 7.2 segments and 8.3 end segments per corner, and a reallocation copies them all.
  reserve_in_huge_pages(pairs, 12 * n);
  reserve_in_huge_pages(end_pairs, 12 * n);
  VisibilityScratch scratch;
  std::vector<int> seen;
  for (std::size_t v = 0; v < n; ++v) {
    const Vec2& p = g.corners[v];
    cells_at_corner(dec, g, static_cast<int>(v), tol, scratch.cells);
    g.more_cells[v] = scratch.cells.size() > 2 ? 1 : 0;
    seen.clear();
    visible_corners(g, p, scratch.cells, tol, scratch, seen, !options.full_sweeps);
    const double budget = options.max_steps_per_corner * static_cast<double>(v + 1) + allowance;
    if (static_cast<double>(scratch.steps) > budget) return std::nullopt;
    for (int w : seen) {
      if (w == static_cast<int>(v)) continue;
      const Vec2& q = g.corners[static_cast<std::size_t>(w)];
      if (!options.full_sweeps && !(q.y() > p.y() || (q.y() == p.y() && q.x() > p.x()))) continue;
      const Vec2 d = q - p;
      const double length = d.norm();
      const bool at_v = g.taut(static_cast<int>(v), d, length);
      const bool at_w = g.taut(w, d, length);
      if (at_v && at_w) {
        pairs.emplace_back(std::min(static_cast<int>(v), w), std::max(static_cast<int>(v), w));
      } else if (at_v) {
        end_pairs.emplace_back(static_cast<int>(v), w);
      } else if (at_w) {
        end_pairs.emplace_back(w, static_cast<int>(v));
      }
    }
  }
  if (options.full_sweeps) {
    // Found from both ends, up to rounding: keep each pair once.
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    std::sort(end_pairs.begin(), end_pairs.end());
    end_pairs.erase(std::unique(end_pairs.begin(), end_pairs.end()), end_pairs.end());
  }
  g.sweep_steps = scratch.steps;
  g.free_angle.resize(n);
  std::transform(g.wedges.begin(), g.wedges.end(), g.free_angle.begin(), free_angle_of);
  rows_of(g, end_pairs, false, g.end_offsets, g.end_edges);
  rows_of(g, pairs, true, g.offsets, g.edges);
  return g;
}

}  // namespace cellfly::geometry
