#include "cellfly/geometry/merged_mesh.hpp"

#include <numeric>

#include "cellfly/geometry/vec2.hpp"

namespace cellfly::geometry {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

// Position of the directed edge from -> to in a counter-clockwise cycle, or -1.
int edge_at(const std::vector<Vec2>& cycle, const Vec2& from, const Vec2& to) {
  const std::size_t n = cycle.size();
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
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::vector<Vec2>> cycle(n);  // counter-clockwise, for each polygon's root
  for (std::size_t c = 0; c < n; ++c) {
    if (nav.cells[c].kind == NavigationMesh::Kind::Triangle) cycle[c].assign(nav.cells[c].pts.begin(), nav.cells[c].pts.end());
  }
  std::vector<char> removed(nav.portals.size(), 0);
  for (std::size_t k = 0; k < nav.portals.size(); ++k) {
    const Portal& p = nav.portals[k];
    if (nav.cells[static_cast<std::size_t>(p.cell_a)].kind != NavigationMesh::Kind::Triangle ||
        nav.cells[static_cast<std::size_t>(p.cell_b)].kind != NavigationMesh::Kind::Triangle || p.end0 == p.end1) {
      continue;
    }
    const int a = find_root(parent, p.cell_a);
    const int b = find_root(parent, p.cell_b);
    if (a == b) continue;
    std::vector<Vec2>& ca = cycle[static_cast<std::size_t>(a)];
    std::vector<Vec2>& cb = cycle[static_cast<std::size_t>(b)];
    if (ca.size() + cb.size() - 2 > max_corners) continue;
    // The edge runs u -> v counter-clockwise in one polygon and v -> u in the other.
    int i = edge_at(ca, p.end0, p.end1);
    int j = edge_at(cb, p.end1, p.end0);
    std::vector<Vec2>* first = &ca;
    std::vector<Vec2>* second = &cb;
    Vec2 u = p.end0;
    Vec2 v = p.end1;
    if (i < 0 || j < 0) {
      i = edge_at(cb, p.end0, p.end1);
      j = edge_at(ca, p.end1, p.end0);
      if (i < 0 || j < 0) continue;
      std::swap(first, second);
    }
    const std::vector<Vec2>& A = *first;  // ..., a_prev, u, v, a_next, ...
    const std::vector<Vec2>& B = *second;  // ..., b_prev, v, u, b_next, ...
    const std::size_t na = A.size();
    const std::size_t nb = B.size();
    const auto ia = static_cast<std::size_t>(i);
    const auto jb = static_cast<std::size_t>(j);
    const Vec2& a_prev = A[(ia + na - 1) % na];
    const Vec2& a_next = A[(ia + 2) % na];
    const Vec2& b_prev = B[(jb + nb - 1) % nb];
    const Vec2& b_next = B[(jb + 2) % nb];
    if (!left_turn(a_prev, u, b_next) || !left_turn(b_prev, v, a_next)) continue;
    std::vector<Vec2> merged;
    merged.reserve(na + nb - 2);
    for (std::size_t s = 0; s < na; ++s) merged.push_back(A[(ia + 1 + s) % na]);  // v, a_next, ..., a_prev, u
    for (std::size_t s = 0; s + 2 < nb; ++s) merged.push_back(B[(jb + 2 + s) % nb]);  // b_next, ..., b_prev
    parent[static_cast<std::size_t>(b)] = a;
    ca = std::move(merged);
    cb.clear();
    cb.shrink_to_fit();
    removed[k] = 1;
  }

  MergedMesh out;
  out.cell_of.assign(n, -1);
  std::vector<int> id(n, -1);
  int count = 0;
  for (std::size_t c = 0; c < n; ++c) {
    const auto root = static_cast<std::size_t>(find_root(parent, static_cast<int>(c)));
    if (id[root] < 0) id[root] = count++;
    out.cell_of[c] = id[root];
  }
  out.mesh.portals.reserve(nav.portals.size());
  for (std::size_t k = 0; k < nav.portals.size(); ++k) {
    if (removed[k]) continue;
    Portal p = nav.portals[k];
    p.cell_a = out.cell_of[static_cast<std::size_t>(p.cell_a)];
    p.cell_b = out.cell_of[static_cast<std::size_t>(p.cell_b)];
    if (p.cell_a == p.cell_b) continue;  // inside one convex polygon (not expected)
    out.mesh.portals.push_back(p);
  }
  out.mesh.index_portals(static_cast<std::size_t>(count));
  return out;
}

}  // namespace cellfly::geometry
