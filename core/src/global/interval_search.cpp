// Any-angle interval search over the portals of a mesh of convex cells, in the manner of
// Polyanya (Cui, Harabor, Grastien, IJCAI 2017), with cells whose walls may be circle arcs, run
// from both ends at once. Why it is exact: docs/global.md.
#include "interval_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>

#include "cellfly/core/scenario_error.hpp"
#include "cellfly/geometry/huge_pages.hpp"
#include "cellfly/geometry/parameter_clip.hpp"
#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::core::global::detail {

void DirectionWorkspace::begin(std::size_t ids) {
  if (nodes.capacity() == 0) {  // growth by doubling would touch fresh 4 KiB pages all the way
    geometry::reserve_in_huge_pages(nodes, std::size_t{1} << 20);
    geometry::reserve_in_huge_pages(heap, std::size_t{1} << 18);
  }
  if (roots.size() < ids) {
    if (roots.capacity() < ids) geometry::reserve_in_huge_pages(roots, ids);
    roots.assign(ids, RootBest{0.0, 0});
    stamp = 0;
  }
  if (++stamp == 0) {  // wrapped around: forget every stamp
    for (RootBest& r : roots) r.stamp = 0;
    stamp = 1;
  }
  nodes.clear();
  heap.clear();
}

void PortalIndex::begin(std::size_t portals) {
  if (heads.size() < portals) {
    if (heads.capacity() < portals) geometry::reserve_in_huge_pages(heads, portals);
    heads.assign(portals, PortalHeads{{-1, -1}, 0});
    stamp = 0;
  }
  if (++stamp == 0) {
    for (PortalHeads& h : heads) h.stamp = 0;
    stamp = 1;
  }
}

namespace {

using geometry::cross;
using geometry::keep_non_negative;
using geometry::Portal;

using Node = IntervalNode;

struct OpenOrder {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const { return a.f != b.f ? a.f > b.f : a.g < b.g; }
};

// min over X in [a, b] of |p - X| + |X - t|, and where it is reached.
struct Via {
  double h;
  Vec2 point;
  bool straight;  // the segment p -> t crosses [a, b]: no bend on the interval
};

Via best_via(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& t) {
  const double via_a = (p - a).norm() + (a - t).norm();
  const double via_b = (p - b).norm() + (b - t).norm();
  const Via ends = via_a <= via_b ? Via{via_a, a, false} : Via{via_b, b, false};
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return ends;
  const Vec2 normal(-ab.y(), ab.x());
  const double sp = normal.dot(p - a);
  const double st = normal.dot(t - a);
  // The path has to reach the line of [a, b]: reflect t when it is on p's side.
  const Vec2 target = sp * st > 0.0 ? Vec2(t - (2.0 * st / len2) * normal) : t;
  const Vec2 pt = target - p;
  const double den = cross(pt, ab);
  if (den == 0.0 || sp == 0.0) return ends;
  const double u = cross(pt, p - a) / den;
  if (u < 0.0 || u > 1.0) return ends;
  return {pt.norm(), a + u * ab, true};
}

// Roots are corners (the mesh's vertices) and, unless every portal end is a corner, the
// portals' two ends.
std::size_t root_ids(std::size_t vertices, bool every_end_numbered, std::size_t portals) {
  return vertices + (every_end_numbered ? 0 : 2 * portals);
}

// The best path found so far through a portal that both directions reached: the forward
// node, the backward node, and where the path crosses the portal (a bend unless straight).
struct Meeting {
  double length = std::numeric_limits<double>::infinity();
  int forward = -1;
  int backward = -1;
  Vec2 point{0.0, 0.0};
  bool straight = true;
};

// One direction of the search: forward from the start (side 0) or backward from the goal
// (side 1). Its key for a node is g + a lower bound on min over X in the interval of
// |root X| + p(X), with the average potential p(X) = (|X target| - |X origin|) / 2, so that
// the two directions may stop once their least keys add up to the best meeting.
class IntervalSearch {
 public:
  IntervalSearch(const SearchInput& in, IntervalSearchWorkspace& workspace, QueryStats& stats, int side,
                 Meeting& meeting)
      : in_(in),
        mesh_(*in.mesh),
        stats_(stats),
        eps_g_(in.tol),
        side_(side),
        origin_(side == 0 ? in.start : in.goal),
        target_(side == 0 ? in.goal : in.start),
        origin_cells_(side == 0 ? in.start_cells : in.goal_cells),
        target_cells_(side == 0 ? in.goal_cells : in.start_cells),
        meeting_(meeting),
        ws_(workspace.directions[side]),
        portal_index_(workspace.portals),
        nodes_(ws_.nodes),
        open_(ws_.heap),
        vertex_ids_(static_cast<int>(in.vertex_count)) {
    ws_.begin(root_ids(in.vertex_count, in.every_end_numbered, mesh_.portals.size()));
    for (int c : target_cells_) {
      const auto row = mesh_.portals_of(c);
      if (row.size() == 1) target_entries_.push_back(row[0]);
    }
  }

  [[nodiscard]] std::size_t open_size() const { return open_.size(); }
  // The other direction, whose nodes this one meets.
  void set_opposite(const IntervalSearch* other) { opposite_ = other; }

  // The origin's nodes: every portal out of its cells, whole.
  void seed() {
    for (int c : origin_cells_) {
      for_each_exit(c, [&](int pi) {
        const Portal& p = portal(pi);
        if (geometry::point_segment_distance(origin_, p.end0, p.end1) <= in_.tol) return;  // the origin is on it
        emit(-1, origin_, 0.0, pi, 0.0, 1.0, p.other(c), -1);
      });
    }
    push_all();
  }

  // The least key on the open list (infinity when it is empty).
  [[nodiscard]] double top_key() const {
    return open_.empty() ? std::numeric_limits<double>::infinity() : open_.front().f;
  }

  // Expands the node with the least key (and at once any single successor it leads to).
  void step() {
    std::pop_heap(open_.begin(), open_.end(), OpenOrder());
    const OpenEntry top = open_.back();
    open_.pop_back();
    if (dominated(nodes_[static_cast<std::size_t>(top.node)])) {
      ++stats_.nodes_pruned;
      return;
    }
    // A node with a single successor is expanded at once (nothing else competes with it).
    int current = top.node;
    for (;;) {
      fresh_.clear();
      expand(current);
      if (fresh_.size() != 1) break;
      current = fresh_[0];
    }
    push_all();
  }

  // The roots of node k's chain, from k's own back to the origin.
  void roots_to_origin(int k, std::vector<Vec2>& out) const {
    int root_id = nodes_[static_cast<std::size_t>(k)].root_id;
    out.push_back(nodes_[static_cast<std::size_t>(k)].root);
    for (int j = nodes_[static_cast<std::size_t>(k)].parent; j >= 0; j = nodes_[static_cast<std::size_t>(j)].parent) {
      const Node& n = nodes_[static_cast<std::size_t>(j)];
      if (n.root_id == root_id) continue;
      root_id = n.root_id;
      out.push_back(n.root);
    }
  }

 private:
  const SearchInput& in_;
  const geometry::ConvexMesh& mesh_;
  QueryStats& stats_;
  double eps_g_;
  int side_;  // 0 forward, 1 backward
  Vec2 origin_;
  Vec2 target_;
  const std::vector<int>& origin_cells_;
  const std::vector<int>& target_cells_;
  Meeting& meeting_;
  const IntervalSearch* opposite_ = nullptr;
  DirectionWorkspace& ws_;
  PortalIndex& portal_index_;
  std::vector<Node>& nodes_;
  std::vector<OpenEntry>& open_;  // a binary heap (OpenOrder)
  int vertex_ids_ = 0;
  std::vector<int> fresh_;                               // nodes made by the last expansion, not yet on the open list
  std::unordered_map<std::uint64_t, double> full_view_;  // (root, cell) expanded whole, with g
  std::vector<int> target_entries_;                      // portals into target cells that have no other portal

  // Slot of a corner id in the workspace: vertex ids first, then portal ends.
  [[nodiscard]] std::size_t slot(int id) const {
    return id >= 0 ? static_cast<std::size_t>(id)
                   : static_cast<std::size_t>(vertex_ids_) + static_cast<std::size_t>(-2 - id);
  }

  [[nodiscard]] const Portal& portal(int k) const { return mesh_.portals[static_cast<std::size_t>(k)]; }
  // The corner at one end of a portal: its vertex id when the mesh numbers corners, else an
  // id of the portal end (below -1).
  [[nodiscard]] int corner_id(int k, int end) const {
    const Portal& p = portal(k);
    const int v = end == 0 ? p.vertex0 : p.vertex1;
    return v >= 0 ? v : -2 - (2 * k + end);
  }
  [[nodiscard]] static std::uint64_t view_key(int root_id, int cell) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(root_id)) << 32) | static_cast<std::uint32_t>(cell);
  }

  // Calls f(portal) for each portal a path may leave `cell` by: into a cell with another way
  // out, or into a target cell.
  template <class F>
  void for_each_exit(int cell, F&& f) const {
    if (mesh_.through_counts.empty()) {  // rows not ordered at preprocessing: filter them here
      for (int pi : mesh_.portals_of(cell)) {
        if (!dead_end(portal(pi).other(cell)) && allowed(pi, cell)) f(pi);
      }
      return;
    }
    for (int pi : mesh_.through_portals_of(cell)) {
      if (allowed(pi, cell)) f(pi);
    }
    for (int pi : target_entries_) {
      const Portal& p = portal(pi);
      if (p.cell_a == cell || p.cell_b == cell) f(pi);
    }
  }

  // Whether a shortest path may leave `cell` by portal k: only a bridge leads to another
  // component, which must be on the forest path between the start's and the goal's (every
  // portal qualifies when the input gives no components).
  [[nodiscard]] bool allowed(int k, int cell) const {
    const Portal& p = portal(k);
    return !p.bridge || in_.component == nullptr || in_.allowed[in_.component[p.other(cell)]] == in_.allowed_stamp;
  }
  [[nodiscard]] bool is_target(int cell) const {
    return std::find(target_cells_.begin(), target_cells_.end(), cell) != target_cells_.end();
  }
  // A cell with one portal leads nowhere but back.
  [[nodiscard]] bool dead_end(int cell) const { return mesh_.portals_of(cell).size() <= 1 && !is_target(cell); }

  [[nodiscard]] bool dominated(const Node& n) const {
    if (n.root_id == -1) return false;
    const std::size_t k = slot(n.root_id);
    const DirectionWorkspace::RootBest& best = ws_.roots[k];
    return best.stamp == ws_.stamp && best.g + eps_g_ < n.g;
  }
  // Records g as a way to reach corner `id`; false when it was reached more cheaply.
  bool claim_root(int id, double g) {
    const std::size_t k = slot(id);
    DirectionWorkspace::RootBest& best = ws_.roots[k];
    if (best.stamp != ws_.stamp) {
      best = {g, ws_.stamp};
      return true;
    }
    if (best.g + eps_g_ < g) {
      ++stats_.nodes_pruned;
      return false;
    }
    best.g = std::min(best.g, g);
    return true;
  }

  void push_all() {
    for (int k : fresh_) {
      open_.push_back({nodes_[static_cast<std::size_t>(k)].f, nodes_[static_cast<std::size_t>(k)].g, k});
      std::push_heap(open_.begin(), open_.end(), OpenOrder());
      ++stats_.nodes_pushed;
    }
    fresh_.clear();
  }

  void emit(int root_id, const Vec2& root, double g, int k, double lo, double hi, int next, int parent) {
    const Portal& p = portal(k);
    const double len = p.length();
    if (lo * len <= in_.tol) lo = 0.0;
    if ((1.0 - hi) * len <= in_.tol) hi = 1.0;
    if (lo > hi) return;
    const bool at_corner = (lo == 0.0 && p.corner0) || (hi == 1.0 && p.corner1);
    if ((hi - lo) * len <= in_.tol && !at_corner) return;  // a sliver seen edge-on: covered by its neighbours
    if (nodes_.size() >= in_.max_nodes) {
      throw LimitError("global: the interval search exceeded " + std::to_string(in_.max_nodes) + " nodes");
    }
    Node n;
    n.root = root;
    n.lo = lo;
    n.hi = hi;
    n.g = g;
    n.f = g + remaining(root, p.point(lo), p.point(hi));
    n.root_id = root_id;
    n.portal = k;
    n.next = next;
    n.parent = parent;
    PortalHeads& heads = portal_index_.at(k);
    n.link = heads.last[side_];
    const int index = static_cast<int>(nodes_.size());
    heads.last[side_] = index;
    nodes_.push_back(n);
    fresh_.push_back(index);
    ++stats_.nodes_generated;
    if (heads.last[1 - side_] >= 0) meet(n, index, heads.last[1 - side_]);
  }

  // A lower bound on |root X| + p(X) for X on [a, b], with p(X) = (|X target| - |X origin|) / 2,
  // from two bounds on |X origin|: |root origin| + |root X|, and the mean of the ends' ways
  // |a origin| + |a X| and |b origin| + |b X| (which add up to |a origin| + |b origin| + |a b|).
  [[nodiscard]] double remaining(const Vec2& root, const Vec2& a, const Vec2& b) const {
    const double via = best_via(root, a, b, target_).h;  // least |root X| + |X target|
    const double through_root = 0.5 * (via - (root - origin_).norm());
    const double near = geometry::point_segment_distance(root, a, b);
    const double through_ends =
        0.5 * (via + near) - 0.25 * ((a - origin_).norm() + (b - origin_).norm() + (b - a).norm());
    return std::max(through_root, through_ends);
  }

  // Joins node n with the other direction's nodes on the same portal, crossing it the other way.
  void meet(const Node& n, int index, int first) {
    const Portal& p = portal(n.portal);
    const double slack = in_.tol / std::max(p.length(), in_.tol);
    for (int j = first; j >= 0;) {
      const Node& m = opposite_->nodes_[static_cast<std::size_t>(j)];
      const int at = j;
      j = m.link;
      if (m.next == n.next) continue;
      double lo = std::max(n.lo, m.lo);
      double hi = std::min(n.hi, m.hi);
      if (lo > hi + slack) continue;
      if (lo > hi) lo = hi = 0.5 * (lo + hi);
      const Via via = best_via(n.root, p.point(lo), p.point(hi), m.root);
      const double length = n.g + m.g + via.h;
      if (length >= meeting_.length) continue;
      meeting_.length = length;
      meeting_.forward = side_ == 0 ? index : at;
      meeting_.backward = side_ == 0 ? at : index;
      meeting_.point = via.point;
      meeting_.straight = via.straight;
    }
  }

  // Every portal of the node's next cell but its own, whole, seen from corner e.
  void turn_everywhere(const Node& n, int index, const Vec2& e, int id) {
    const double leg = (e - n.root).norm();
    // Turning where the root already is keeps the root (a zero-length leg adds no bend).
    const bool same = leg <= in_.tol;
    const Vec2 root = same ? n.root : e;
    const int root_id = same ? n.root_id : id;
    const double g = same ? n.g : n.g + leg;
    if (!same && !claim_root(id, g)) return;
    // The root sees all of the cell: once per (root, cell) is enough, which also ends walks
    // around a point shared by several cells.
    const auto [it, inserted] = full_view_.try_emplace(view_key(root_id, n.next), g);
    if (!inserted) {
      if (it->second <= g + eps_g_) {
        ++stats_.nodes_pruned;
        return;
      }
      it->second = g;
    }
    for_each_exit(n.next, [&](int pi) {
      if (pi != n.portal) emit(root_id, root, g, pi, 0.0, 1.0, portal(pi).other(n.next), index);
    });
  }

  // Whether the part [lo, hi] of portal p is (within tolerance) the single point x.
  [[nodiscard]] bool only_point(const Portal& p, double lo, double hi, const Vec2& x) const {
    return (p.point(lo) - x).norm() <= in_.tol && (p.point(hi) - x).norm() <= in_.tol;
  }

  void expand(int index) {
    ++stats_.nodes_expanded;
    const Node n = nodes_[static_cast<std::size_t>(index)];
    // The far cell's portals are read below, in a loop whose loads would otherwise miss the
    // cache one after another.
    for (int pi : mesh_.through_portals_of(n.next)) __builtin_prefetch(&portal(pi));
    const Portal& q = portal(n.portal);
    const Vec2 a = q.point(n.lo);
    const Vec2 b = q.point(n.hi);
    const bool a_corner = n.lo == 0.0 && q.corner0;
    const bool b_corner = n.hi == 1.0 && q.corner1;
    const int a_id = corner_id(n.portal, 0);
    const int b_id = corner_id(n.portal, 1);
    const Vec2 da = a - n.root;
    const Vec2 db = b - n.root;
    const double c = cross(da, db);
    const double reach = std::max(da.norm(), db.norm());
    if ((b - a).norm() <= in_.tol || std::abs(c) <= in_.tol * reach) {
      // The root sees the interval edge-on (or it is a point): the cone through it is a ray,
      // and the only way on is to turn at its nearer end, if that is a corner.
      const bool use_a = (b - a).norm() <= in_.tol ? a_corner : da.squaredNorm() <= db.squaredNorm();
      if (use_a ? a_corner : b_corner) turn_everywhere(n, index, use_a ? a : b, use_a ? a_id : b_id);
      return;
    }
    // Right and left ends as seen from the root (left is counter-clockwise of right).
    const bool a_right = c > 0.0;
    const Vec2 r = a_right ? a : b;
    const Vec2 l = a_right ? b : a;
    const Vec2 dr = r - n.root;
    const Vec2 dl = l - n.root;
    const double eps_r = in_.tol * dr.norm();
    const double eps_l = in_.tol * dl.norm();
    const double g_r = n.g + dr.norm();
    const double g_l = n.g + dl.norm();
    const int r_id = a_right ? a_id : b_id;
    const int l_id = a_right ? b_id : a_id;
    const bool turn_r = (a_right ? a_corner : b_corner) && claim_root(r_id, g_r);
    const bool turn_l = (a_right ? b_corner : a_corner) && claim_root(l_id, g_l);
    for_each_exit(n.next, [&](int pi) {
      if (pi == n.portal) return;
      const Portal& p = portal(pi);
      const int next = p.other(n.next);
      const double r0 = cross(dr, p.end0 - n.root);  // >= 0: on the cone's side of the right ray
      const double r1 = cross(dr, p.end1 - n.root);
      const double l0 = cross(dl, p.end0 - n.root);  // <= 0: on the cone's side of the left ray
      const double l1 = cross(dl, p.end1 - n.root);
      // The cone itself with no tolerance: a tolerance band would let a ray that passes
      // through a point shared by several cells leak into all of them, round and round.
      double lo = 0.0;
      double hi = 1.0;
      keep_non_negative(lo, hi, r0, r1);
      keep_non_negative(lo, hi, -l0, -l1);
      if (lo <= hi) emit(n.root_id, n.root, n.g, pi, lo, hi, next, index);
      // A corner end on the cone's edge (within tolerance) is kept as a point, where the
      // path may go on by turning: rounding must not hide it from both neighbouring cones.
      if (p.corner0 && (lo > hi || lo > 0.0) && r0 >= -eps_r && l0 <= eps_l) {
        emit(n.root_id, n.root, n.g, pi, 0.0, 0.0, next, index);
      }
      if (p.corner1 && (lo > hi || hi < 1.0) && r1 >= -eps_r && l1 <= eps_l) {
        emit(n.root_id, n.root, n.g, pi, 1.0, 1.0, next, index);
      }
      // Beyond a corner end, the part of the cell the root cannot see through the interval.
      // (Where that part of a portal is only the corner itself, the root's cone already holds
      // the corner, and turning there is done from the cone's node.)
      if (turn_r) {
        lo = 0.0;
        hi = 1.0;
        keep_non_negative(lo, hi, -r0, -r1);
        if (lo <= hi && !only_point(p, lo, hi, r)) emit(r_id, r, g_r, pi, lo, hi, next, index);
      }
      if (turn_l) {
        lo = 0.0;
        hi = 1.0;
        keep_non_negative(lo, hi, l0, l1);
        if (lo <= hi && !only_point(p, lo, hi, l)) emit(l_id, l, g_l, pi, lo, hi, next, index);
      }
    });
  }
};

}  // namespace

SearchPath interval_search(const SearchInput& input, IntervalSearchWorkspace& workspace, QueryStats& stats) {
  Meeting meeting;
  workspace.portals.begin(input.mesh->portals.size());
  IntervalSearch forward(input, workspace, stats, 0, meeting);
  IntervalSearch backward(input, workspace, stats, 1, meeting);
  forward.set_opposite(&backward);
  backward.set_opposite(&forward);
  forward.seed();
  backward.seed();
  // While a path shorter than the best meeting exists, each direction holds an open node on
  // it and the two keys add up to at most its length: stop once they add up to more. Either
  // direction may be expanded; the one with the smaller open list keeps the work balanced.
  for (;;) {
    const double kf = forward.top_key();
    const double kb = backward.top_key();
    if (kf + kb >= meeting.length || std::isinf(kf) || std::isinf(kb)) break;
    (forward.open_size() <= backward.open_size() ? forward : backward).step();
  }
  SearchPath out;
  if (meeting.forward < 0) return out;
  out.found = true;
  out.length = meeting.length;
  forward.roots_to_origin(meeting.forward, out.bends);
  std::reverse(out.bends.begin(), out.bends.end());
  if (!meeting.straight) out.bends.push_back(meeting.point);
  backward.roots_to_origin(meeting.backward, out.bends);
  // A zero-length turn keeps its root, a meeting may be at a root.
  out.drop_repeated_bends(input.tol, input.goal);
  return out;
}

void IntervalSearchWorkspace::prepare(const geometry::ConvexMesh& mesh, std::size_t vertex_count,
                                      bool every_end_numbered) {
  const std::size_t ids = root_ids(vertex_count, every_end_numbered, mesh.portals.size());
  directions[0].begin(ids);
  directions[1].begin(ids);
  portals.begin(mesh.portals.size());
}

}  // namespace cellfly::core::global::detail
