#include "cellfly/geometry/merged_mesh.hpp"

#include <utility>

#include "cellfly/geometry/disjoint_sets.hpp"
#include "cellfly/geometry/huge_pages.hpp"
#include "cellfly/geometry/vec2.hpp"

namespace cellfly::geometry {

namespace {

// Position of the directed edge from -> to in a counter-clockwise cycle of n points, or -1.
int edge_at(const Vec2* cycle, std::size_t n, const Vec2& from, const Vec2& to) {
  for (std::size_t i = 0; i < n; ++i) {
    if (cycle[i] == from && cycle[(i + 1) % n] == to) return static_cast<int>(i);
  }
  return -1;
}

// A strict left turn prev -> at -> next (rounding-safe: nearly straight does not count).
bool left_turn(const Vec2& prev, const Vec2& at, const Vec2& next) {
  const Vec2 d0 = at - prev;
  const Vec2 d1 = next - at;
  return cross(d0, d1) > 1e-9 * d0.norm() * d1.norm();
}

}  // namespace

MergedMesh merge_convex_cells(const NavigationMesh& nav, std::size_t max_corners) {
  const std::size_t n = nav.cells.size();
  DisjointSets polygon(n);  // triangles -> the polygon they have merged into
  // Each polygon's counter-clockwise cycle, at its root: points [start, start + size) of a
  // pool that merged cycles are appended to (one allocation for them all).
  std::vector<Vec2> pool;
  reserve_in_huge_pages(pool, 6 * n);
  std::vector<std::size_t> start(n, 0);
  std::vector<std::size_t> size(n, 0);
  for (std::size_t c = 0; c < n; ++c) {
    if (nav.cells[c].kind != NavigationMesh::Kind::Triangle) continue;
    start[c] = pool.size();
    size[c] = 3;
    pool.insert(pool.end(), nav.cells[c].pts.begin(), nav.cells[c].pts.end());
  }
  for (const Portal& p : nav.portals) {
    if (nav.cells[static_cast<std::size_t>(p.cell_a)].kind != NavigationMesh::Kind::Triangle ||
        nav.cells[static_cast<std::size_t>(p.cell_b)].kind != NavigationMesh::Kind::Triangle || p.end0 == p.end1) {
      continue;
    }
    auto a = static_cast<std::size_t>(polygon.find(p.cell_a));
    auto b = static_cast<std::size_t>(polygon.find(p.cell_b));
    if (a == b || size[a] + size[b] - 2 > max_corners) continue;
    // The edge runs u -> v counter-clockwise in polygon a and v -> u in polygon b.
    int i = edge_at(pool.data() + start[a], size[a], p.end0, p.end1);
    int j = edge_at(pool.data() + start[b], size[b], p.end1, p.end0);
    if (i < 0 || j < 0) {
      std::swap(a, b);
      i = edge_at(pool.data() + start[a], size[a], p.end0, p.end1);
      j = edge_at(pool.data() + start[b], size[b], p.end1, p.end0);
      if (i < 0 || j < 0) continue;
    }
    const std::size_t na = size[a];
    const std::size_t nb = size[b];
    const auto ia = static_cast<std::size_t>(i);
    const auto jb = static_cast<std::size_t>(j);
    auto A = [&](std::size_t s) { return pool[start[a] + (ia + s) % na]; };  // A(0) = u, A(1) = v
    auto B = [&](std::size_t s) { return pool[start[b] + (jb + s) % nb]; };  // B(0) = v, B(1) = u
    if (!left_turn(A(na - 1), p.end0, B(2)) || !left_turn(B(nb - 1), p.end1, A(2))) continue;
    const std::size_t merged = pool.size();
    for (std::size_t s = 1; s <= na; ++s) pool.push_back(A(s));  // v, a_next, ..., a_prev, u
    for (std::size_t s = 2; s < nb; ++s) pool.push_back(B(s));   // b_next, ..., b_prev
    polygon.join_into(static_cast<int>(b), static_cast<int>(a));
    start[a] = merged;
    size[a] = na + nb - 2;
  }

  MergedMesh out;
  int count = 0;
  out.cell_of = polygon.labels(count);
  reserve_in_huge_pages(out.mesh.portals, nav.portals.size());
  for (Portal p : nav.portals) {
    p.cell_a = out.cell_of[static_cast<std::size_t>(p.cell_a)];
    p.cell_b = out.cell_of[static_cast<std::size_t>(p.cell_b)];
    if (p.cell_a != p.cell_b) out.mesh.portals.push_back(p);  // else removed by a merge
  }
  out.mesh.index_portals(static_cast<std::size_t>(count));
  out.mesh.order_dead_ends_last();
  return out;
}

}  // namespace cellfly::geometry
