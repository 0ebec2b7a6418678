#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "cellfly/geometry/cell_sides.hpp"
#include "cellfly/geometry/coverage_decomposition.hpp"

namespace cellfly::geometry {

/// The uncovered wedge at a corner, where circles a and b cross on the coverage boundary: near
/// the corner the coverage is the two disks, and the wedge between them is bounded by the two
/// circles' tangents there. ray_a is circle a's tangent pointing out of disk b, ray_b circle b's
/// pointing out of disk a (unit vectors); both zero where the wedge is not known (tangent disks
/// pinch the coverage to a point there).
struct CornerWedge {
  Vec2 ray_a{0.0, 0.0};
  Vec2 ray_b{0.0, 0.0};
};

struct CornerEdge {
  int to = -1;
  /// The segment's direction, counterclockwise from its corner's CornerGraph::free_angle, in
  /// [0, 2 pi) (from the x axis where the corner's wedge is not known); 0 in end edges.
  float angle = 0.0F;
  double length = 0.0;
};

/// The corners of the coverage boundary (the crossing points of circles that no other disk
/// covers) and the straight segments between them that stay in the coverage and are *taut*:
/// at neither end does the uncovered wedge lie on both sides of the segment's line. A shortest
/// path bends only at corners, and at each bend it wraps the wedge, which then lies on one side
/// of both legs; so the graph holds every shortest path between corners, and with the taut
/// segments from the start and to the goal, every shortest path between two points (the rule of
/// sparse visibility graphs, Oh and Leong 2017).
struct CornerGraph {
  std::vector<Vec2> corners;
  std::vector<CornerWedge> wedges;
  /// Per corner, the direction (angle from the x axis) of the wedge ray from which the covered
  /// directions begin, counterclockwise, and run to the other ray; NaN where the wedge is not
  /// known. Each corner's search edges are sorted by their angle from it.
  std::vector<float> free_angle;
  std::vector<int> portal_of;  ///< corner -> the decomposition portal it ends
  /// 1 where more cells than its portal's two meet at the corner (three circles through one point)
  std::vector<char> more_cells;
  CellSides sides;                ///< the decomposition's cells' sides, with corner ids, for the sweeps
  std::vector<int> offsets;       ///< edges of corner c: edges[offsets[c] .. offsets[c + 1])
  std::vector<CornerEdge> edges;  ///< both directions of every segment
  /// Segments in the coverage that are taut at one end only: from that end, a path may take
  /// them to *end* at the other (for exact distances to corners, not for search).
  std::vector<int> end_offsets;
  std::vector<CornerEdge> end_edges;
  long sweep_steps = 0;  ///< cones the build's sweeps followed through a cell (a measure of its work)

  [[nodiscard]] std::size_t corner_count() const { return corners.size(); }
  [[nodiscard]] std::span<const CornerEdge> end_edges_of(int c) const {
    const auto b = static_cast<std::size_t>(end_offsets[static_cast<std::size_t>(c)]);
    const auto e = static_cast<std::size_t>(end_offsets[static_cast<std::size_t>(c) + 1]);
    return {end_edges.data() + b, e - b};
  }
  [[nodiscard]] std::span<const CornerEdge> edges_of(int c) const {
    const auto b = static_cast<std::size_t>(offsets[static_cast<std::size_t>(c)]);
    const auto e = static_cast<std::size_t>(offsets[static_cast<std::size_t>(c) + 1]);
    return {edges.data() + b, e - b};
  }
  /// The edges of corner c along which a shortest path that arrives at c in direction
  /// `arrival` (an angle from the x axis) may go on: those that turn round c's wedge, which then
  /// lies between the two legs (between the straight continuation and the nearer wedge ray, by
  /// a margin of kTurnMargin radians for rounding). A turn the other way, or past the ray, can
  /// be cut short. Every edge where the wedge is not known.
  [[nodiscard]] std::span<const CornerEdge> onward_edges(int c, float arrival) const;
  /// onward_edges for a corner whose edges (sorted by angle) are `all` and whose free_angle
  /// is `base` (for callers that keep these elsewhere).
  [[nodiscard]] static std::span<const CornerEdge> onward_run(std::span<const CornerEdge> all, float base,
                                                              float arrival) {
    if (std::isnan(base)) return all;
    constexpr float kTwoPiF = 6.28318530717958647692F;
    float a = arrival - base;
    a -= kTwoPiF * std::floor(a / kTwoPiF);
    if (a > kTwoPiF - kTurnMargin) a -= kTwoPiF;
    // The covered directions run from 0 to the far ray. Arriving at angle a < pi, the wedge is
    // on the right: the path may turn right down to the ray at 0; else it is on the left, and
    // the path may turn left up to the far ray.
    std::size_t i = 0;
    if (a < kTwoPiF / 2.0F) {
      while (i < all.size() && all[i].angle <= a + kTurnMargin) ++i;
      return all.first(i);
    }
    while (i < all.size() && all[all.size() - 1 - i].angle >= a - kTurnMargin) ++i;
    return all.last(i);
  }
  /// The angle from the x axis of edge e of corner c (an arrival direction at e.to).
  [[nodiscard]] float direction_angle(int c, const CornerEdge& e) const {
    return direction_angle(free_angle[static_cast<std::size_t>(c)], e);
  }
  /// The same, for an edge of a corner whose free_angle is `base`.
  [[nodiscard]] static float direction_angle(float base, const CornerEdge& e) {
    return std::isnan(base) ? e.angle : e.angle + base;
  }
  static constexpr float kTurnMargin = 1e-4F;
  /// Whether a segment along direction d may be a leg of a shortest path that bends at corner
  /// c: false when c's wedge lies on both sides of the segment's line (by a margin for rounding).
  [[nodiscard]] bool taut(int c, const Vec2& d) const { return taut(c, d, d.norm()); }
  /// The same, given |d|.
  [[nodiscard]] bool taut(int c, const Vec2& d, double length) const {
    const CornerWedge& w = wedges[static_cast<std::size_t>(c)];
    const double sa = cross(d, w.ray_a);
    const double sb = cross(d, w.ray_b);
    const double margin = 1e-12 * length;
    return !((sa > margin && sb < -margin) || (sa < -margin && sb > margin));
  }
  [[nodiscard]] std::size_t memory_bytes() const {
    return corners.capacity() * sizeof(Vec2) + wedges.capacity() * sizeof(CornerWedge) +
           free_angle.capacity() * sizeof(float) +
           (portal_of.capacity() + offsets.capacity() + end_offsets.capacity()) * sizeof(int) + more_cells.capacity() +
           sides.memory_bytes() + (edges.capacity() + end_edges.capacity()) * sizeof(CornerEdge);
  }
};

/// Scratch storage of visibility sweeps, reused from one sweep to the next.
struct VisibilityScratch {
  struct Cone {
    Vec2 a;  // the cone's two rays pass through a and b, on the side it enters by
    Vec2 b;
    int twin;   // that side's index in CornerGraph::sides (seen from the cell entered)
    int begin;  // the cell entered: its sides' first index and count
    int count;
  };
  std::vector<std::uint32_t> seen;
  std::uint32_t stamp = 0;
  std::vector<Cone> stack;
  std::vector<int> cells;
  long steps = 0;  ///< cones followed through a cell, over all sweeps

  /// Sizes the marks for a graph of `corners` corners (visible_corners does so when needed).
  void prepare(std::size_t corners) {
    if (seen.size() < corners) {
      seen.assign(corners, 0);
      stamp = 0;
    }
  }
};

/// Appends to `out` every corner that the point p sees (the segment stays in the coverage), each
/// once: a sweep of cones from p through the convex power cells (graph.sides), starting from
/// `cells` (the cells whose closure holds p, seen whole). With `upper_half`, only the corners q
/// with q.y >= p.y are looked for (some of those with q.y == p.y may be missed or repeated from
/// the other end).
void visible_corners(const CornerGraph& graph, const Vec2& p, std::span<const int> cells, double tol,
                     VisibilityScratch& scratch, std::vector<int>& out, bool upper_half = false);

/// The cells whose closure holds corner c (into `cells`): the two of its portal, and across any
/// portal of theirs that passes through it (three circles through one point).
void cells_at_corner(const CoverageDecomposition& dec, const CornerGraph& graph, int c, double tol,
                     std::vector<int>& cells);

/// Appends to `out` every corner that corner c sees (c itself excluded): visible_corners from
/// every cell whose closure holds c.
void visible_from_corner(const CoverageDecomposition& dec, const CornerGraph& graph, int c, double tol,
                         VisibilityScratch& scratch, std::vector<int>& out);

/// How the graph is built, and when not to build it.
struct CornerGraphOptions {
  /// Give up (nullopt) once the sweeps have followed more cones than this many per corner swept
  /// so far (after an allowance of a thousand corners' worth): on
  /// open coverage every corner sees hundreds of others and the graph is large and slow to build.
  double max_steps_per_corner = 160.0;
  /// Sweep each corner's whole surroundings instead of its upper half-plane (twice the work;
  /// the same graph, for tests).
  bool full_sweeps = false;
};

/// The graph of a decomposition, by one visibility sweep per corner; nullopt when the sweeps
/// exceed options.max_steps_per_corner.
std::optional<CornerGraph> build_corner_graph(const CoverageDecomposition& dec, double tol,
                                              const CornerGraphOptions& options = {});

}  // namespace cellfly::geometry
