// The only translation unit of the navigation mesh that sees CGAL: a constrained Delaunay
// triangulation of the coverage's corners with the chords of its boundary arcs as
// constraints.
#include "cellfly/geometry/navigation_mesh.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <deque>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "cellfly/geometry/huge_pages.hpp"

namespace cellfly::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
struct FaceData {
  int level = -1;  // nesting level: odd inside the domain
  int cell = -1;   // mesh cell of a domain triangle
};
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<FaceData, Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;
using Point = Cdt::Point;

// An arc of circle `station` from corner `from` to corner `to`, counter-clockwise around its
// cell; `into` is the portal whose first end is `to` (around that cell).
struct Arc {
  int station;
  int from;
  int to;
  int into;
};

long long chord_key(int a, int b) { return (static_cast<long long>(a) << 32) | static_cast<unsigned>(b); }

// Nesting levels by flood fill from the infinite face; crossing a constraint adds one,
// except a doubled chord (two arcs over the same chord, a flat piece of the domain).
// `doubled`: sorted chord keys.
bool is_doubled(const std::vector<long long>& doubled, long long key) {
  return !doubled.empty() && std::binary_search(doubled.begin(), doubled.end(), key);
}

void mark_levels(Cdt& cdt, const std::vector<long long>& doubled) {
  auto crosses = [&](const Cdt::Edge& e) {
    if (!cdt.is_constrained(e)) return false;
    const int a = e.first->vertex(Cdt::ccw(e.second))->info();
    const int b = e.first->vertex(Cdt::cw(e.second))->info();
    return !is_doubled(doubled, chord_key(std::min(a, b), std::max(a, b)));
  };
  std::deque<Cdt::Face_handle> border{cdt.infinite_face()};
  cdt.infinite_face()->info().level = 0;
  std::deque<Cdt::Face_handle> queue;
  while (!border.empty()) {
    queue.push_back(border.front());
    border.pop_front();
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle g = f->neighbor(i);
        if (g->info().level != -1) continue;
        if (crosses(Cdt::Edge(f, i))) {
          g->info().level = f->info().level + 1;
          border.push_back(g);
        } else {
          g->info().level = f->info().level;
          queue.push_back(g);
        }
      }
    }
  }
}

}  // namespace

bool NavigationMesh::contains(int cell, const Vec2& p, double tol) const {
  const Cell& c = cells[static_cast<std::size_t>(cell)];
  switch (c.kind) {
    case Kind::Triangle:
      for (int k = 0; k < 3; ++k) {
        const Vec2& a = c.pts[static_cast<std::size_t>(k)];
        const Vec2& b = c.pts[static_cast<std::size_t>((k + 1) % 3)];
        const double len = (b - a).norm();
        if (cross(b - a, p - a) < -tol * len) return false;
      }
      return true;
    case Kind::Cap: {
      if ((p - c.pts[2]).norm() > c.radius + tol) return false;
      const Vec2 d = c.pts[1] - c.pts[0];
      return cross(d, p - c.pts[0]) <= tol * d.norm();
    }
    case Kind::Disk:
      return (p - c.pts[2]).norm() <= c.radius + tol;
  }
  return false;
}

std::pair<Vec2, Vec2> NavigationMesh::bounds(int cell) const {
  const Cell& c = cells[static_cast<std::size_t>(cell)];
  if (c.kind == Kind::Triangle) {
    return {c.pts[0].cwiseMin(c.pts[1]).cwiseMin(c.pts[2]), c.pts[0].cwiseMax(c.pts[1]).cwiseMax(c.pts[2])};
  }
  const Vec2 r(c.radius, c.radius);
  return {c.pts[2] - r, c.pts[2] + r};
}

NavigationMesh build_navigation_mesh(const CoverageDecomposition& dec) {
  NavigationMesh mesh;
  const std::size_t portal_count = dec.portals.size();

  // Corners: every portal end that is one; a touching point is one corner.
  std::vector<int> end_vertex(2 * portal_count, -1);
  for (std::size_t k = 0; k < portal_count; ++k) {
    const Portal& p = dec.portals[k];
    if (p.corner0) {
      end_vertex[2 * k] = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(p.end0);
    }
    if (p.corner1) {
      if (p.corner0 && p.end1 == p.end0) {
        end_vertex[2 * k + 1] = end_vertex[2 * k];
      } else {
        end_vertex[2 * k + 1] = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(p.end1);
      }
    }
  }
  auto first_vertex = [&](int k, int cell) { return end_vertex[2 * static_cast<std::size_t>(k) + (dec.first_end_is_end0(k, cell) ? 0 : 1)]; };
  auto last_vertex = [&](int k, int cell) { return end_vertex[2 * static_cast<std::size_t>(k) + (dec.first_end_is_end0(k, cell) ? 1 : 0)]; };

  // Arcs between consecutive portals of each cell that meet at corners; whole disks.
  std::vector<Arc> arcs;
  std::vector<int> disk_stations;
  for (std::size_t c = 0; c < dec.station_count(); ++c) {
    if (!dec.has_cell[c]) continue;
    const int cell = static_cast<int>(c);
    const auto row = dec.portals_of(cell);
    if (row.empty()) {
      if (dec.isolated[c]) disk_stations.push_back(cell);
      continue;
    }
    for (std::size_t k = 0; k < row.size(); ++k) {
      const int p = row[k];
      const int q = row[(k + 1) % row.size()];
      const int from = last_vertex(p, cell);
      if (from < 0) continue;  // the portals meet at a power vertex inside the coverage
      const int to = first_vertex(q, cell);
      if (to < 0) throw std::logic_error("navigation mesh: an arc of station " + std::to_string(c) + " ends inside the coverage");
      arcs.push_back({cell, from, to, q});
    }
  }

  // The constrained triangulation, vertices inserted in spatial order (a point met twice is
  // one vertex, named by the corner inserted first).
  std::vector<std::pair<Point, int>> points;
  points.reserve(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    points.emplace_back(Point(mesh.vertices[v].x(), mesh.vertices[v].y()), static_cast<int>(v));
  }
  CGAL::spatial_sort(points.begin(), points.end(),
                     CGAL::Spatial_sort_traits_adapter_2<Kernel, CGAL::First_of_pair_property_map<std::pair<Point, int>>>());
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handle(mesh.vertices.size());
  std::vector<int> alias(mesh.vertices.size());
  Cdt::Face_handle hint;
  for (const auto& [pt, id] : points) {
    const std::size_t before = cdt.number_of_vertices();
    const Cdt::Vertex_handle vh = cdt.insert(pt, hint);
    if (cdt.number_of_vertices() > before) vh->info() = id;  // a new vertex
    handle[static_cast<std::size_t>(id)] = vh;
    alias[static_cast<std::size_t>(id)] = vh->info();
    hint = vh->face();
  }
  for (Arc& a : arcs) {
    a.from = alias[static_cast<std::size_t>(a.from)];
    a.to = alias[static_cast<std::size_t>(a.to)];
  }
  // Chords that two arcs share (sorted keys).
  std::vector<long long> chords;
  chords.reserve(arcs.size());
  for (const Arc& a : arcs) {
    if (a.from != a.to) chords.push_back(chord_key(std::min(a.from, a.to), std::max(a.from, a.to)));
  }
  std::sort(chords.begin(), chords.end());
  std::vector<long long> doubled;
  for (std::size_t k = 1; k < chords.size(); ++k) {
    if (chords[k] == chords[k - 1] && (doubled.empty() || doubled.back() != chords[k])) doubled.push_back(chords[k]);
  }
  try {
    for (const Arc& a : arcs) {
      if (a.from != a.to) cdt.insert_constraint(handle[static_cast<std::size_t>(a.from)], handle[static_cast<std::size_t>(a.to)]);
    }
  } catch (const Cdt::Intersection_of_constraints_exception&) {
    throw std::logic_error("navigation mesh: two chords of the coverage boundary cross");
  }
  if (cdt.dimension() == 2) mark_levels(cdt, doubled);

  // Triangles of the domain (odd nesting level), then their shared edges.
  auto vertex_id = [&](Cdt::Face_handle f, int i) { return f->vertex(i)->info(); };
  std::vector<std::pair<long long, int>> chord_side;  // chord -> the domain triangle along it
  chord_side.reserve(arcs.size());
  reserve_in_huge_pages(mesh.cells, 2 * cdt.number_of_faces() / 2 + arcs.size() + disk_stations.size() + 1);
  reserve_in_huge_pages(mesh.portals, 3 * cdt.number_of_faces() / 2 + arcs.size() + 1);
  if (cdt.dimension() == 2) {
    for (Cdt::Face_handle f : cdt.finite_face_handles()) {
      if (f->info().level % 2 != 1) continue;
      f->info().cell = static_cast<int>(mesh.cells.size());
      NavigationMesh::Cell cell;
      cell.kind = NavigationMesh::Kind::Triangle;
      for (int k = 0; k < 3; ++k) {
        const Point& pt = f->vertex(k)->point();
        cell.pts[static_cast<std::size_t>(k)] = Vec2(pt.x(), pt.y());
      }
      mesh.cells.push_back(cell);
    }
    for (Cdt::Face_handle f : cdt.finite_face_handles()) {
      if (f->info().cell < 0) continue;
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle g = f->neighbor(i);
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          const int u = vertex_id(f, Cdt::ccw(i));
          const int w = vertex_id(f, Cdt::cw(i));
          chord_side.emplace_back(chord_key(std::min(u, w), std::max(u, w)), f->info().cell);
          continue;
        }
        if (g->info().cell < f->info().cell) continue;
        if (g->info().cell < 0) throw std::logic_error("navigation mesh: the domain leaks across an unconstrained edge");
        Portal p;
        p.cell_a = f->info().cell;
        p.cell_b = g->info().cell;
        p.vertex0 = vertex_id(f, Cdt::ccw(i));
        p.vertex1 = vertex_id(f, Cdt::cw(i));
        p.end0 = mesh.vertices[static_cast<std::size_t>(p.vertex0)];
        p.end1 = mesh.vertices[static_cast<std::size_t>(p.vertex1)];
        p.corner0 = p.corner1 = true;
        mesh.portals.push_back(p);
      }
    }
  }

  std::sort(chord_side.begin(), chord_side.end());
  auto triangle_along = [&](long long key) {
    const auto it = std::lower_bound(chord_side.begin(), chord_side.end(), std::make_pair(key, -1));
    return it != chord_side.end() && it->first == key ? it->second : -1;
  };

  // Caps (and whole disks), joined through their chord to the triangle on its other side, or
  // to the cap across a doubled chord.
  std::vector<int> cap_into(2 * portal_count, -1);  // (portal, side) -> cell reaching its first end
  std::unordered_map<long long, int> open_double;    // doubled chord -> first cap seen
  auto add_portal = [&](int a, int b, int va, int vb) {
    Portal p;
    p.cell_a = a;
    p.cell_b = b;
    p.vertex0 = va;
    p.vertex1 = vb;
    p.end0 = mesh.vertices[static_cast<std::size_t>(va)];
    p.end1 = mesh.vertices[static_cast<std::size_t>(vb)];
    p.corner0 = p.corner1 = true;
    mesh.portals.push_back(p);
  };
  for (const Arc& a : arcs) {
    const Disk& d = dec.disks[static_cast<std::size_t>(a.station)];
    NavigationMesh::Cell cell;
    cell.station = a.station;
    cell.radius = d.radius;
    cell.pts[2] = d.center;
    const int index = static_cast<int>(mesh.cells.size());
    const Portal& into = dec.portals[static_cast<std::size_t>(a.into)];
    cap_into[2 * static_cast<std::size_t>(a.into) + (into.cell_a == a.station ? 0 : 1)] = index;
    if (a.from == a.to) {
      cell.kind = NavigationMesh::Kind::Disk;  // the arc is the whole circle
      mesh.cells.push_back(cell);
      continue;
    }
    cell.kind = NavigationMesh::Kind::Cap;
    cell.pts[0] = mesh.vertices[static_cast<std::size_t>(a.from)];
    cell.pts[1] = mesh.vertices[static_cast<std::size_t>(a.to)];
    mesh.cells.push_back(cell);
    const long long key = chord_key(std::min(a.from, a.to), std::max(a.from, a.to));
    if (is_doubled(doubled, key)) {
      const auto [it, first] = open_double.try_emplace(key, index);
      if (!first) add_portal(it->second, index, a.from, a.to);
      continue;
    }
    const int triangle = triangle_along(key);
    if (triangle < 0) {
      throw std::logic_error("navigation mesh: a chord of the coverage boundary borders no triangle of the domain");
    }
    add_portal(index, triangle, a.from, a.to);
  }
  for (int s : disk_stations) {
    const Disk& d = dec.disks[static_cast<std::size_t>(s)];
    NavigationMesh::Cell cell;
    cell.kind = NavigationMesh::Kind::Disk;
    cell.station = s;
    cell.radius = d.radius;
    cell.pts[2] = d.center;
    mesh.cells.push_back(cell);
  }
  // Touching points of tangent disks join the cells that reach them from either side.
  for (std::size_t k = 0; k < portal_count; ++k) {
    const Portal& p = dec.portals[k];
    if (!(p.corner0 && p.corner1 && p.end0 == p.end1)) continue;
    const int a = cap_into[2 * k];
    const int b = cap_into[2 * k + 1];
    if (a < 0 || b < 0) throw std::logic_error("navigation mesh: a touching point with no cell on one side");
    const int v = alias[static_cast<std::size_t>(end_vertex[2 * k])];
    add_portal(a, b, v, v);
  }
  mesh.index_portals(mesh.cells.size());
  return mesh;
}

}  // namespace cellfly::geometry
