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
using FaceBase =
    CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<FaceData, Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds,
                                                       CGAL::No_constraint_intersection_requiring_constructions_tag>;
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
    case Kind::Disk: return (p - c.pts[2]).norm() <= c.radius + tol;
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

namespace {

// Stage 1. Corners: every portal end that is one; a touching point is one corner. Returns the
// mesh vertex of each portal end (2 k + 0 for end0, 2 k + 1 for end1), -1 where it is none.
std::vector<int> add_corner_vertices(const CoverageDecomposition& dec, NavigationMesh& mesh) {
  std::vector<int> end_vertex(2 * dec.portals.size(), -1);
  for (std::size_t k = 0; k < dec.portals.size(); ++k) {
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
  return end_vertex;
}

struct BoundaryArcs {
  std::vector<Arc> arcs;
  std::vector<int> disk_stations;  // isolated disks: the whole circle with no portal
};

// Stage 2. Arcs between consecutive portals of each cell that meet at corners; whole disks.
BoundaryArcs boundary_arcs(const CoverageDecomposition& dec, const std::vector<int>& end_vertex) {
  auto first_vertex = [&](int k, int cell) {
    return end_vertex[2 * static_cast<std::size_t>(k) + (dec.first_end_is_end0(k, cell) ? 0 : 1)];
  };
  auto last_vertex = [&](int k, int cell) {
    return end_vertex[2 * static_cast<std::size_t>(k) + (dec.first_end_is_end0(k, cell) ? 1 : 0)];
  };
  BoundaryArcs out;
  for (std::size_t c = 0; c < dec.station_count(); ++c) {
    if (!dec.has_cell[c]) continue;
    const int cell = static_cast<int>(c);
    const auto row = dec.portals_of(cell);
    if (row.empty()) {
      if (dec.isolated[c]) out.disk_stations.push_back(cell);
      continue;
    }
    for (std::size_t k = 0; k < row.size(); ++k) {
      const int p = row[k];
      const int q = row[(k + 1) % row.size()];
      const int from = last_vertex(p, cell);
      if (from < 0) continue;  // the portals meet at a power vertex inside the coverage
      const int to = first_vertex(q, cell);
      if (to < 0)
        throw std::logic_error("navigation mesh: an arc of station " + std::to_string(c) + " ends inside the coverage");
      out.arcs.push_back({cell, from, to, q});
    }
  }
  return out;
}

struct CornerTriangulation {
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handle;  // of each mesh vertex
  std::vector<int> alias;                  // each mesh vertex's name in the triangulation
  std::vector<long long> doubled;          // chords that two arcs share, sorted
};

// Stage 3. The constrained triangulation, vertices inserted in spatial order (a point met twice
// is one vertex, named by the corner inserted first), the arcs' chords as constraints, and the
// faces' nesting levels. Renames the arcs' ends to the vertices' names.
void triangulate_corners(const std::vector<Vec2>& vertices, std::vector<Arc>& arcs, CornerTriangulation& t) {
  std::vector<std::pair<Point, int>> points;
  points.reserve(vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    points.emplace_back(Point(vertices[v].x(), vertices[v].y()), static_cast<int>(v));
  }
  CGAL::spatial_sort(
      points.begin(), points.end(),
      CGAL::Spatial_sort_traits_adapter_2<Kernel, CGAL::First_of_pair_property_map<std::pair<Point, int>>>());
  t.handle.resize(vertices.size());
  t.alias.resize(vertices.size());
  Cdt::Face_handle hint;
  for (const auto& [pt, id] : points) {
    const std::size_t before = t.cdt.number_of_vertices();
    const Cdt::Vertex_handle vh = t.cdt.insert(pt, hint);
    if (t.cdt.number_of_vertices() > before) vh->info() = id;  // a new vertex
    t.handle[static_cast<std::size_t>(id)] = vh;
    t.alias[static_cast<std::size_t>(id)] = vh->info();
    hint = vh->face();
  }
  for (Arc& a : arcs) {
    a.from = t.alias[static_cast<std::size_t>(a.from)];
    a.to = t.alias[static_cast<std::size_t>(a.to)];
  }
  std::vector<long long> chords;
  chords.reserve(arcs.size());
  for (const Arc& a : arcs) {
    if (a.from != a.to) chords.push_back(chord_key(std::min(a.from, a.to), std::max(a.from, a.to)));
  }
  std::sort(chords.begin(), chords.end());
  for (std::size_t k = 1; k < chords.size(); ++k) {
    if (chords[k] == chords[k - 1] && (t.doubled.empty() || t.doubled.back() != chords[k]))
      t.doubled.push_back(chords[k]);
  }
  try {
    for (const Arc& a : arcs) {
      if (a.from != a.to)
        t.cdt.insert_constraint(t.handle[static_cast<std::size_t>(a.from)], t.handle[static_cast<std::size_t>(a.to)]);
    }
  } catch (const Cdt::Intersection_of_constraints_exception&) {
    throw std::logic_error("navigation mesh: two chords of the coverage boundary cross");
  }
  if (t.cdt.dimension() == 2) mark_levels(t.cdt, t.doubled);
}

void add_portal(NavigationMesh& mesh, int a, int b, int va, int vb) {
  Portal p;
  p.cell_a = a;
  p.cell_b = b;
  p.vertex0 = va;
  p.vertex1 = vb;
  p.end0 = mesh.vertices[static_cast<std::size_t>(va)];
  p.end1 = mesh.vertices[static_cast<std::size_t>(vb)];
  p.corner0 = p.corner1 = true;
  mesh.portals.push_back(p);
}

// Stage 4. Triangles of the domain (odd nesting level) as cells, then their shared edges as
// portals. Returns, sorted, each constrained chord with the domain triangle along it.
std::vector<std::pair<long long, int>> add_domain_triangles(Cdt& cdt, std::size_t arc_count, NavigationMesh& mesh) {
  std::vector<std::pair<long long, int>> chord_side;
  if (cdt.dimension() != 2) return chord_side;
  auto vertex_id = [&](Cdt::Face_handle f, int i) { return f->vertex(i)->info(); };
  chord_side.reserve(arc_count);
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
      add_portal(mesh, f->info().cell, g->info().cell, vertex_id(f, Cdt::ccw(i)), vertex_id(f, Cdt::cw(i)));
    }
  }
  std::sort(chord_side.begin(), chord_side.end());
  return chord_side;
}

// Stage 5. Caps (and whole disks), joined through their chord to the triangle on its other
// side, or to the cap across a doubled chord. Returns, for each (portal, side), the cell that
// reaches the portal's first end from that side.
std::vector<int> add_caps(const CoverageDecomposition& dec, const std::vector<Arc>& arcs,
                          const std::vector<long long>& doubled,
                          const std::vector<std::pair<long long, int>>& chord_side, NavigationMesh& mesh) {
  auto triangle_along = [&](long long key) {
    const auto it = std::lower_bound(chord_side.begin(), chord_side.end(), std::make_pair(key, -1));
    return it != chord_side.end() && it->first == key ? it->second : -1;
  };
  std::vector<int> cap_into(2 * dec.portals.size(), -1);
  std::unordered_map<long long, int> open_double;  // doubled chord -> first cap seen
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
      if (!first) add_portal(mesh, it->second, index, a.from, a.to);
      continue;
    }
    const int triangle = triangle_along(key);
    if (triangle < 0) {
      throw std::logic_error("navigation mesh: a chord of the coverage boundary borders no triangle of the domain");
    }
    add_portal(mesh, index, triangle, a.from, a.to);
  }
  return cap_into;
}

void add_whole_disks(const CoverageDecomposition& dec, const std::vector<int>& disk_stations, NavigationMesh& mesh) {
  for (int s : disk_stations) {
    const Disk& d = dec.disks[static_cast<std::size_t>(s)];
    NavigationMesh::Cell cell;
    cell.kind = NavigationMesh::Kind::Disk;
    cell.station = s;
    cell.radius = d.radius;
    cell.pts[2] = d.center;
    mesh.cells.push_back(cell);
  }
}

// Stage 6. Touching points of tangent disks join the cells that reach them from either side.
void join_touching_points(const CoverageDecomposition& dec, const std::vector<int>& end_vertex,
                          const std::vector<int>& alias, const std::vector<int>& cap_into, NavigationMesh& mesh) {
  for (std::size_t k = 0; k < dec.portals.size(); ++k) {
    const Portal& p = dec.portals[k];
    if (!(p.corner0 && p.corner1 && p.end0 == p.end1)) continue;
    const int a = cap_into[2 * k];
    const int b = cap_into[2 * k + 1];
    if (a < 0 || b < 0) throw std::logic_error("navigation mesh: a touching point with no cell on one side");
    const int v = alias[static_cast<std::size_t>(end_vertex[2 * k])];
    add_portal(mesh, a, b, v, v);
  }
}

}  // namespace

NavigationMesh build_navigation_mesh(const CoverageDecomposition& dec) {
  NavigationMesh mesh;
  const std::vector<int> end_vertex = add_corner_vertices(dec, mesh);
  BoundaryArcs boundary = boundary_arcs(dec, end_vertex);
  CornerTriangulation t;
  triangulate_corners(mesh.vertices, boundary.arcs, t);
  const std::size_t faces = t.cdt.number_of_faces();
  reserve_in_huge_pages(mesh.cells, 2 * faces / 2 + boundary.arcs.size() + boundary.disk_stations.size() + 1);
  reserve_in_huge_pages(mesh.portals, 3 * faces / 2 + boundary.arcs.size() + 1);
  const std::vector<std::pair<long long, int>> chord_side = add_domain_triangles(t.cdt, boundary.arcs.size(), mesh);
  const std::vector<int> cap_into = add_caps(dec, boundary.arcs, t.doubled, chord_side, mesh);
  add_whole_disks(dec, boundary.disk_stations, mesh);
  join_touching_points(dec, end_vertex, t.alias, cap_into, mesh);
  mesh.index_portals(mesh.cells.size());
  return mesh;
}

}  // namespace cellfly::geometry
