// The decomposition from CGAL's regular triangulation with exact predicates, which gives the
// power diagram's adjacency (a Delaunay triangulation where every radius is the same). The other
// exact decisions take their signs from polynomial_sign.hpp; the constructions are in double.
#include "cellfly/geometry/coverage_decomposition.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cstdint>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "cellfly/geometry/circle_intersection.hpp"
#include "cellfly/geometry/disjoint_sets.hpp"
#include "cellfly/geometry/huge_pages.hpp"
#include "polynomial_sign.hpp"
#include "power_vertex_side.hpp"

namespace cellfly::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase =
    CGAL::Triangulation_vertex_base_with_info_2<int, Kernel, CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
// Per face: its index, and the portal of each of its three edges (-1 for none).
struct FaceData {
  int index = -1;
  std::array<int, 3> portal{-1, -1, -1};
};
using FaceBase =
    CGAL::Triangulation_face_base_with_info_2<FaceData, Kernel, CGAL::Regular_triangulation_face_base_2<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Regular = CGAL::Regular_triangulation_2<Kernel, Tds>;
// Equal radii make the power diagram the Voronoi diagram: the Delaunay triangulation, cheaper to
// build than the regular one (no weights in its predicates, no hidden points to keep).
using Delaunay = CGAL::Delaunay_triangulation_2<
    Kernel, CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>,
                                                 CGAL::Triangulation_face_base_with_info_2<FaceData, Kernel>>>;

// A disk as a site of either triangulation.
Regular::Weighted_point site_of(const Disk& d, const Regular*) {
  return {Regular::Bare_point(d.center.x(), d.center.y()), d.radius * d.radius};
}
Delaunay::Point site_of(const Disk& d, const Delaunay*) { return {d.center.x(), d.center.y()}; }

void validate(const std::vector<Disk>& disks) {
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const Disk& d = disks[i];
    if (!std::isfinite(d.center.x()) || !std::isfinite(d.center.y()) || !std::isfinite(d.radius) || d.radius < 0.0) {
      throw std::invalid_argument("decompose_coverage: disk " + std::to_string(i) +
                                  " has a non-finite centre or a negative or non-finite radius");
    }
  }
}

// Disks equal within tolerance (intersect_circles calls them Coincident) keep one cell: the
// first in (x, index) order.
std::vector<int> representatives(const std::vector<Disk>& disks) {
  std::vector<int> rep(disks.size());
  std::iota(rep.begin(), rep.end(), 0);
  double rmax = 0.0;
  for (const Disk& d : disks) rmax = std::max(rmax, d.radius);
  const double window = 2.0 * slack(rmax);
  std::vector<int> order(rep);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double xa = disks[static_cast<std::size_t>(a)].center.x();
    const double xb = disks[static_cast<std::size_t>(b)].center.x();
    return xa != xb ? xa < xb : a < b;
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int a = order[k];
    if (rep[static_cast<std::size_t>(a)] != a) continue;
    const Disk& da = disks[static_cast<std::size_t>(a)];
    for (std::size_t m = k + 1; m < order.size(); ++m) {
      const int b = order[m];
      const Disk& db = disks[static_cast<std::size_t>(b)];
      if (db.center.x() - da.center.x() > window) break;
      if (rep[static_cast<std::size_t>(b)] == b && intersect_circles(da, db).relation == CircleRelation::Coincident) {
        rep[static_cast<std::size_t>(b)] = a;
      }
    }
  }
  return rep;
}

// The radical axis of disks a, b as foot + t * left, with foot on the line of centres and
// left the unit normal to the left of a -> b (the frame of intersect_circles).
struct RadicalAxis {
  Vec2 foot;
  Vec2 left;
  double x = 0.0;  // signed distance from centre a to the foot

  RadicalAxis(const Disk& a, const Disk& b) {
    const Vec2 delta = b.center - a.center;
    const double d = delta.norm();
    const Vec2 dir = delta / d;
    x = (d * d + a.radius * a.radius - b.radius * b.radius) / (2.0 * d);
    foot = a.center + dir * x;
    left = Vec2(-dir.y(), dir.x());
  }
  [[nodiscard]] double param(const Vec2& p) const { return (p - foot).dot(left); }
};

// The power vertex (weighted circumcentre) of a triangle of disks, relative to centre a.
Vec2 power_vertex(const Disk& a, const Disk& b, const Disk& c) {
  const Vec2 u = b.center - a.center;
  const Vec2 v = c.center - a.center;
  const double alpha = 0.5 * (u.squaredNorm() + a.radius * a.radius - b.radius * b.radius);
  const double beta = 0.5 * (v.squaredNorm() + a.radius * a.radius - c.radius * c.radius);
  const double det = cross(u, v);
  const Vec2 y = (alpha * Vec2(v.y(), -v.x()) - beta * Vec2(u.y(), -u.x())) / det;
  return a.center + y;
}

// A generous bound on the rounding error of power_vertex(a, b, c) (a thin triangle's vertex
// is ill-conditioned), 1e-12 where eps would do; with max-norms, no square roots.
double power_vertex_error(const Disk& a, const Disk& b, const Disk& c) {
  const Vec2 u = b.center - a.center;
  const Vec2 v = c.center - a.center;
  const double nu = std::max(std::abs(u.x()), std::abs(u.y()));
  const double nv = std::max(std::abs(v.x()), std::abs(v.y()));
  const double ra2 = a.radius * a.radius;
  const double alpha = 2.0 * nu * nu + ra2 + b.radius * b.radius;
  const double beta = 2.0 * nv * nv + ra2 + c.radius * c.radius;
  const double det = std::abs(cross(u, v));
  const double coordinates = std::max({std::abs(a.center.x()), std::abs(a.center.y()), nu, nv});
  const double numerator = 2.0 * (alpha * nv + beta * nu);
  // The numerator's rounding over |det|, and det's own (relative eps |u| |v| / |det|) on top.
  return det > 0.0 ? 1e-12 * (numerator / det * (1.0 + 2.0 * nu * nv / det) + coordinates)
                   : std::numeric_limits<double>::infinity();
}

// One end of a power edge: none (the edge is unbounded that way), or a power vertex inside
// the disks, on their circles (a corner where three or more circles meet), or outside them.
// The decision is exact and made once per class of faces with the same power vertex, so every
// portal meeting at a power vertex agrees on it and on its coordinates.
struct EdgeEnd {
  bool bounded = false;
  bool inside = false;
  bool on = false;
  Vec2 point{0.0, 0.0};
};

// The portal of neighbours a, b whose power edge runs from `right` (end at lower axis
// parameter) to `left_end`. False when the edge misses the disks' common chord.
bool make_portal(const std::vector<Disk>& disks, int a, int b, const EdgeEnd& right, const EdgeEnd& left_end,
                 Portal& out) {
  const Disk& da = disks[static_cast<std::size_t>(a)];
  const Disk& db = disks[static_cast<std::size_t>(b)];
  const double tol = slack(da.radius) + slack(db.radius);
  const CircleIntersection cs = intersect_circles(da, db);
  out.cell_a = a;
  out.cell_b = b;
  if (cs.relation == CircleRelation::ExternalTangent || cs.relation == CircleRelation::InternalTangent) {
    // Only the touching point (about t = 0 on the axis) can be shared; where a third circle
    // passes through it, it is that power vertex, whose coordinates the other portals share.
    const RadicalAxis axis(da, db);
    if (left_end.bounded && !left_end.on && axis.param(left_end.point) < -tol) return false;
    if (right.bounded && !right.on && axis.param(right.point) > tol) return false;
    out.end0 = out.end1 = left_end.on ? left_end.point : right.on ? right.point : cs.points[0];
    out.corner0 = out.corner1 = true;
    return true;
  }
  if (cs.relation != CircleRelation::Crossing) return false;
  const RadicalAxis axis(da, db);
  // A power vertex on the circles is one of the two crossing points: the edge ends there. An
  // edge that meets the lens only at such a corner still joins the two cells there, as a
  // tangency does: a portal of one point, so that cells which touch only at a point where three
  // or more circles meet stay connected.
  auto point_portal = [&](const Vec2& at) {
    out.end0 = out.end1 = at;
    out.corner0 = out.corner1 = true;
    return true;
  };
  if (left_end.on && axis.param(left_end.point) < 0.0) return point_portal(left_end.point);
  if (right.on && axis.param(right.point) > 0.0) return point_portal(right.point);
  // Upper (left) end: the power vertex if inside the disks (or on them); else the chord's end,
  // provided the edge reaches the chord from above (the vertex lies beyond it, t > 0).
  if (left_end.on) {
    out.end1 = left_end.point;
    out.corner1 = true;
  } else if (!left_end.bounded || (!left_end.inside && axis.param(left_end.point) > 0.0)) {
    out.end1 = cs.points[0];
    out.corner1 = true;
  } else if (left_end.inside) {
    out.end1 = left_end.point;
    out.corner1 = false;
  } else {
    return false;
  }
  if (right.on) {
    out.end0 = right.point;
    out.corner0 = true;
  } else if (!right.bounded || (!right.inside && axis.param(right.point) < 0.0)) {
    out.end0 = cs.points[1];
    out.corner0 = true;
  } else if (right.inside) {
    out.end0 = right.point;
    out.corner0 = false;
  } else {
    return false;
  }
  const double lo = axis.param(out.end0);
  const double hi = axis.param(out.end1);
  if (!out.corner0 && !out.corner1 && hi - lo <= tol) {
    return false;  // a zero-length edge of cocircular sites: the cells only touch at a point
  }
  return lo <= hi + tol;
}

}  // namespace

std::size_t CoverageDecomposition::memory_bytes() const {
  return ConvexMesh::memory_bytes() + disks.capacity() * sizeof(Disk) + representative.capacity() * sizeof(int) +
         has_cell.capacity() + isolated.capacity();
}

namespace {

// Whether disk a lies in disk b (|ca - cb| + ra <= rb), exactly: intervals, then Mpzf.
bool disk_inside(const Disk& a, const Disk& b) {
  if (a.radius > b.radius) return false;
  using exact_sign::difference;
  return exact_sign::polynomial_sign([&](auto zero) {
           using NT = decltype(zero);
           const NT dx = difference<NT>(a.center.x(), b.center.x());
           const NT dy = difference<NT>(a.center.y(), b.center.y());
           const NT dr = difference<NT>(b.radius, a.radius);
           return dr * dr - dx * dx - dy * dy;  // >= 0 when inside (dr >= 0 above)
         }) >= 0;
}

// Whether site p lies on the power circle of face f (the two faces then share their power
// vertex): exact, CGAL's predicates.
bool on_power_circle(const Regular& rt, Regular::Face_handle f, const Regular::Weighted_point& p) {
  return rt.power_test(f, p) == CGAL::ON_ORIENTED_BOUNDARY;
}
bool on_power_circle(const Delaunay& dt, Delaunay::Face_handle f, const Delaunay::Point& p) {
  return dt.side_of_oriented_circle(f, p) == CGAL::ON_ORIENTED_BOUNDARY;
}

// The stations at the ends of a triangulation edge, as CGAL reports it.
template <class Triangulation>
std::pair<int, int> stations_of(const typename Triangulation::Edge& e) {
  return {e.first->vertex(Triangulation::ccw(e.second))->info(), e.first->vertex(Triangulation::cw(e.second))->info()};
}

// Each finite edge with its key (lower station << 32 | higher station), sorted by the key.
template <class Triangulation>
using KeyedEdges = std::vector<std::pair<std::uint64_t, typename Triangulation::Edge>>;

// The finite edges in a canonical order and direction (lower station first). CGAL reports each
// edge from the face of lower address, so its own order and direction depend on the memory
// layout, and with them the portals' numbering and the last bits of their ends.
// Each pair of stations has at most one edge: sorted by the pair (lower station, then higher),
// read once per edge. Placed by buckets of the lower station (two passes, linear time, no
// second buffer), then sorted within each bucket (the few edges of one vertex).
template <class Triangulation>
KeyedEdges<Triangulation> canonical_edges(const Triangulation& rt, std::size_t station_count) {
  auto key_of = [&](const typename Triangulation::Edge& e) {
    const auto [a, b] = stations_of<Triangulation>(e);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) |
           static_cast<std::uint32_t>(std::max(a, b));
  };
  std::vector<std::size_t> bucket(station_count + 1, 0);
  for (const typename Triangulation::Edge& e : rt.finite_edges()) ++bucket[(key_of(e) >> 32) + 1];
  for (std::size_t k = 0; k < station_count; ++k) bucket[k + 1] += bucket[k];
  KeyedEdges<Triangulation> keyed(bucket.back());
  {
    std::vector<std::size_t> fill(bucket.begin(), bucket.end() - 1);
    for (const typename Triangulation::Edge& e : rt.finite_edges()) {
      const std::uint64_t key = key_of(e);
      keyed[fill[key >> 32]++] = {key, e};
    }
  }
  for (std::size_t k = 0; k < station_count; ++k) {
    std::sort(keyed.begin() + static_cast<std::ptrdiff_t>(bucket[k]),
              keyed.begin() + static_cast<std::ptrdiff_t>(bucket[k + 1]),
              [](const auto& x, const auto& y) { return x.first < y.first; });
  }
  return keyed;
}

// The power vertex of each finite face (by its index), and the class of faces with the same
// power vertex (four or more sites on one power circle), named by its first face. Only the
// class's first face is classified (classify_power_vertices).
struct PowerVertices {
  std::vector<EdgeEnd> face_end;
  std::vector<int> face_class;
};

// Numbers the finite faces and computes their power vertices, grouped by CGAL's exact
// predicate. Empty below dimension 2.
template <class Triangulation>
PowerVertices shared_power_vertices(const Triangulation& rt, const KeyedEdges<Triangulation>& keyed,
                                    const std::vector<Disk>& disks) {
  PowerVertices out;
  if (rt.dimension() != 2) return out;
  auto disk_of = [&](typename Triangulation::Vertex_handle v) -> const Disk& {
    return disks[static_cast<std::size_t>(v->info())];
  };
  std::vector<EdgeEnd>& face_end = out.face_end;
  std::vector<double> vertex_error;
  face_end.reserve(rt.number_of_faces());
  vertex_error.reserve(rt.number_of_faces());
  for (typename Triangulation::Face_handle f : rt.finite_face_handles()) {
    f->info().index = static_cast<int>(face_end.size());
    EdgeEnd e;
    const Disk& a = disk_of(f->vertex(0));
    const Disk& b = disk_of(f->vertex(1));
    const Disk& c = disk_of(f->vertex(2));
    e.point = power_vertex(a, b, c);
    face_end.push_back(e);
    vertex_error.push_back(power_vertex_error(a, b, c));
  }
  DisjointSets same_vertex(face_end.size());
  for (const auto& [key, e] : keyed) {
    const typename Triangulation::Face_handle f = e.first;
    const typename Triangulation::Face_handle g = f->neighbor(e.second);
    if (rt.is_infinite(f) || rt.is_infinite(g)) continue;
    // Faces with one power vertex compute it to a few ulps of the same point: the exact
    // predicate is asked only where the computed vertices are that close.
    const auto kf = static_cast<std::size_t>(f->info().index);
    const auto kg = static_cast<std::size_t>(g->info().index);
    const Vec2 gap = face_end[kf].point - face_end[kg].point;
    const double reach = vertex_error[kf] + vertex_error[kg];
    if (std::abs(gap.x()) > reach || std::abs(gap.y()) > reach) continue;
    const auto& opposite = g->vertex(g->index(f))->point();
    if (on_power_circle(rt, f, opposite)) same_vertex.join_into(f->info().index, g->info().index);
  }
  std::vector<double>().swap(vertex_error);
  // Each class is represented by its first face (the order of the faces does not depend on
  // memory addresses; the order in which the edges joined them does).
  out.face_class.resize(face_end.size());
  std::vector<int> first_of_root(face_end.size(), -1);
  for (std::size_t k = 0; k < face_end.size(); ++k) {
    int& first = first_of_root[static_cast<std::size_t>(same_vertex.find(static_cast<int>(k)))];
    if (first < 0) first = static_cast<int>(k);
    out.face_class[k] = first;
  }
  return out;
}

// Whether each class's power vertex lies inside, on or outside its disks, decided exactly once
// per class (on its first face).
template <class Triangulation>
void classify_power_vertices(const Triangulation& rt, const std::vector<Disk>& disks, PowerVertices& vertices) {
  if (rt.dimension() != 2) return;
  auto disk_of = [&](typename Triangulation::Vertex_handle v) -> const Disk& {
    return disks[static_cast<std::size_t>(v->info())];
  };
  for (typename Triangulation::Face_handle f : rt.finite_face_handles()) {
    const auto k = static_cast<std::size_t>(f->info().index);
    if (vertices.face_class[k] != static_cast<int>(k)) continue;
    EdgeEnd& e = vertices.face_end[k];
    e.bounded = true;
    const int side = power_vertex_side(disk_of(f->vertex(0)), disk_of(f->vertex(1)), disk_of(f->vertex(2)));
    e.inside = side < 0;
    e.on = side == 0;
  }
}

// Whether site v lies between its neighbours u and w on their line, its power circle through
// theirs (the three lifted points collinear): then v's power cell lies on the common radical
// axis of u and w and has no interior. Exact (CGAL's filtered predicates).
bool between_on_common_axis(const Regular& rt, Regular::Vertex_handle u, Regular::Vertex_handle v,
                            Regular::Vertex_handle w) {
  return rt.orientation(u->point(), v->point(), w->point()) == CGAL::COLLINEAR &&
         rt.collinear_between(u->point(), v->point(), w->point()) &&
         rt.power_test(u->point(), w->point(), v->point()) == CGAL::ON_ORIENTED_BOUNDARY;
}

// Removes the sites whose power cell is a segment (or a ray) of a radical axis shared with two
// neighbours: circles of one pencil, with collinear centres, all through the same two points
// or none. Such a disk is covered by the others (its cell has no interior), but kept, its
// portals with either neighbour would each compute the pencil's common points on their own (a
// few ulps apart where the points are irrational) and cross or leave slivers in the
// navigation mesh. Without it the neighbours meet in one portal, their common chord.
// In dimension 2 such a site lies on an edge of the lifted lower hull, so the faces on either
// side of it share one power vertex: only the sites of faces in a class of several are tried.
// True when a site was removed (the faces and their numbering are then stale).
bool remove_cells_on_a_radical_axis(Regular& rt, const PowerVertices& vertices) {
  if (rt.dimension() < 1) return false;
  std::vector<Regular::Vertex_handle> candidates;
  if (rt.dimension() == 1) {
    for (Regular::Vertex_handle v : rt.finite_vertex_handles()) candidates.push_back(v);
  } else {
    const std::vector<int>& face_class = vertices.face_class;
    bool any = false;
    for (std::size_t k = 0; k < face_class.size() && !any; ++k) any = face_class[k] != static_cast<int>(k);
    if (!any) return false;
    std::vector<char> in_shared_class(face_class.size(), 0);
    for (std::size_t k = 0; k < face_class.size(); ++k) {
      const auto first = static_cast<std::size_t>(face_class[k]);
      if (first != k) in_shared_class[k] = in_shared_class[first] = 1;
    }
    for (Regular::Face_handle f : rt.finite_face_handles()) {
      if (in_shared_class[static_cast<std::size_t>(f->info().index)] == 0) continue;
      for (int i = 0; i < 3; ++i) candidates.push_back(f->vertex(i));
    }
    std::sort(candidates.begin(), candidates.end(), [](auto x, auto y) { return x->info() < y->info(); });
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  }
  std::vector<Regular::Vertex_handle> flat;
  std::vector<Regular::Vertex_handle> around;
  for (Regular::Vertex_handle v : candidates) {
    around.clear();
    Regular::Vertex_circulator vc = rt.incident_vertices(v);
    const Regular::Vertex_circulator done = vc;
    if (vc == nullptr) continue;
    do {
      if (!rt.is_infinite(vc)) around.push_back(vc);
    } while (++vc != done);
    bool is_flat = false;
    for (std::size_t i = 0; i < around.size() && !is_flat; ++i) {
      for (std::size_t j = i + 1; j < around.size() && !is_flat; ++j) {
        is_flat = between_on_common_axis(rt, around[i], v, around[j]);
      }
    }
    if (is_flat) flat.push_back(v);
  }
  // In the order of their stations, as the removals of contained disks.
  std::sort(flat.begin(), flat.end(), [](auto x, auto y) { return x->info() < y->info(); });
  for (Regular::Vertex_handle v : flat) rt.remove(v);
  return !flat.empty();
}
bool remove_cells_on_a_radical_axis(Delaunay&, const PowerVertices&) {
  return false;  // equal radii: three collinear sites never share a radical axis
}

// Inserts a site for each station that is its own representative (duplicates share one).
// Returns the number of sites.
template <class Triangulation>
std::size_t insert_sites(const std::vector<Disk>& disks, const std::vector<int>& representative, Triangulation& rt) {
  const Triangulation* const kind = nullptr;
  std::vector<std::pair<decltype(site_of(disks.front(), kind)), int>> sites;
  sites.reserve(disks.size());
  for (std::size_t i = 0; i < disks.size(); ++i) {
    if (representative[i] != static_cast<int>(i)) continue;
    sites.emplace_back(site_of(disks[i], kind), static_cast<int>(i));
  }
  rt.insert(sites.begin(), sites.end());
  return sites.size();
}

// A disk inside a neighbour's (touching it or not) adds nothing to the coverage, but a cell of
// it that only touches its neighbours (internal tangency: a single point) would split the cells
// around it: it is left out, its neighbour standing for it (`representative`).
void remove_disks_inside_neighbours(const std::vector<Disk>& disks, Regular& rt, std::vector<int>& representative) {
  if (rt.dimension() < 1) return;
  auto disk_of = [&](Regular::Vertex_handle v) -> const Disk& { return disks[static_cast<std::size_t>(v->info())]; };
  // The edges in the order of their stations: CGAL's order follows memory addresses, and the
  // order of the removals below decides how a hole with co-circular sites is filled.
  using Vertex = Regular::Vertex_handle;
  std::vector<std::pair<Vertex, Vertex>> edges;
  for (const Regular::Edge& e : rt.finite_edges()) {
    Vertex u = e.first->vertex(Regular::ccw(e.second));
    Vertex w = e.first->vertex(Regular::cw(e.second));
    if (u->info() > w->info()) std::swap(u, w);
    edges.emplace_back(u, w);
  }
  std::sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) {
    return std::pair{x.first->info(), x.second->info()} < std::pair{y.first->info(), y.second->info()};
  });
  std::vector<std::pair<Vertex, int>> inside;
  std::vector<char> marked(disks.size(), 0);
  for (const auto& [u, w] : edges) {
    // Every contained disk is marked: a chain of containers ends at a disk that is in none, as
    // equal disks have one representative already.
    for (const auto& [in, around] : {std::pair{u, w}, std::pair{w, u}}) {
      if (marked[static_cast<std::size_t>(in->info())] != 0) continue;
      if (disk_inside(disk_of(in), disk_of(around))) {
        marked[static_cast<std::size_t>(in->info())] = 1;
        inside.emplace_back(in, around->info());
      }
    }
  }
  for (const auto& [v, container] : inside) representative[static_cast<std::size_t>(v->info())] = container;
  for (const auto& [v, container] : inside) {
    int rep = container;
    for (std::size_t guard = 0; marked[static_cast<std::size_t>(rep)] != 0 && guard < inside.size(); ++guard) {
      rep = representative[static_cast<std::size_t>(rep)];
    }
    representative[static_cast<std::size_t>(v->info())] = rep;
  }
  std::sort(inside.begin(), inside.end(),
            [](const auto& x, const auto& y) { return x.first->info() < y.first->info(); });
  for (const auto& [v, container] : inside) {
    (void)container;
    rt.remove(v);
  }
}
void remove_disks_inside_neighbours(const std::vector<Disk>&, Delaunay&, std::vector<int>&) {
  // equal radii: a disk lies inside another only as its duplicate, which has no site
}

// The portals of the triangulation's edges, in the canonical order of `keyed`, each recorded on
// the two faces along its edge (FaceData::portal). Returns the neighbours whose power edge
// misses their lens (no portal).
template <class Triangulation>
std::vector<std::pair<int, int>> add_portals(Triangulation& rt, const KeyedEdges<Triangulation>& keyed,
                                             const PowerVertices& vertices, const std::vector<Disk>& disks,
                                             std::size_t site_count, CoverageDecomposition& out) {
  auto end_of = [&](typename Triangulation::Face_handle f) {
    return rt.is_infinite(f) ? EdgeEnd{}
                             : vertices.face_end[static_cast<std::size_t>(
                                   vertices.face_class[static_cast<std::size_t>(f->info().index)])];
  };
  reserve_in_huge_pages(out.portals, 3 * site_count);
  std::vector<std::pair<int, int>> without_portal;
  for (const auto& [key, e] : keyed) {
    const typename Triangulation::Face_handle f = e.first;
    const int i = e.second;
    auto [a, b] = stations_of<Triangulation>(e);
    EdgeEnd left_end;
    EdgeEnd right_end;
    if (rt.dimension() == 2) {
      left_end = end_of(f);
      right_end = end_of(f->neighbor(i));
    }
    if (a > b) {  // the same edge directed b -> a: its left and right swap
      std::swap(a, b);
      std::swap(left_end, right_end);
    }
    Portal p;
    if (!make_portal(disks, a, b, right_end, left_end, p)) {
      without_portal.emplace_back(a, b);
      continue;
    }
    const int index = static_cast<int>(out.portals.size());
    out.portals.push_back(p);
    if (rt.dimension() == 2) {
      f->info().portal[static_cast<std::size_t>(i)] = index;
      const typename Triangulation::Face_handle g = f->neighbor(i);
      g->info().portal[static_cast<std::size_t>(g->index(f))] = index;
    }
  }
  return without_portal;
}

// Rows: each cell's portals counter-clockwise (the order of its edges around the vertex),
// gathered vertex by vertex into one list, then laid out cell by cell.
template <class Triangulation>
void lay_out_rows(const Triangulation& rt, std::size_t station_count, CoverageDecomposition& out) {
  std::vector<int> gathered;
  gathered.reserve(2 * out.portals.size());
  std::vector<std::pair<int, int>> row_of(station_count, {0, 0});  // cell -> (first in gathered, count)
  if (rt.dimension() == 2) {
    for (typename Triangulation::Vertex_handle v : rt.finite_vertex_handles()) {
      const auto first = static_cast<int>(gathered.size());
      typename Triangulation::Edge_circulator ec = rt.incident_edges(v);
      const typename Triangulation::Edge_circulator done = ec;
      do {
        if (rt.is_infinite(*ec)) continue;
        const int k = ec->first->info().portal[static_cast<std::size_t>(ec->second)];
        if (k >= 0) gathered.push_back(k);
      } while (++ec != done);
      row_of[static_cast<std::size_t>(v->info())] = {first, static_cast<int>(gathered.size()) - first};
    }
  } else {
    std::vector<std::vector<int>> rows(station_count);
    for (std::size_t k = 0; k < out.portals.size(); ++k) {
      rows[static_cast<std::size_t>(out.portals[k].cell_a)].push_back(static_cast<int>(k));
      rows[static_cast<std::size_t>(out.portals[k].cell_b)].push_back(static_cast<int>(k));
    }
    for (std::size_t c = 0; c < station_count; ++c) {
      row_of[c] = {static_cast<int>(gathered.size()), static_cast<int>(rows[c].size())};
      gathered.insert(gathered.end(), rows[c].begin(), rows[c].end());
    }
  }
  out.portal_offsets.assign(station_count + 1, 0);
  for (std::size_t c = 0; c < station_count; ++c) out.portal_offsets[c + 1] = out.portal_offsets[c] + row_of[c].second;
  out.portal_ids.resize(static_cast<std::size_t>(out.portal_offsets.back()));
  for (std::size_t c = 0; c < station_count; ++c) {
    std::copy_n(gathered.begin() + row_of[c].first, row_of[c].second, out.portal_ids.begin() + out.portal_offsets[c]);
  }
}

// The union's components are those of the triangulation's edges between overlapping disks (the
// power diagram restricted to the union is connected where the union is): the portals must join
// the same stations, or a portal was lost. Throws std::logic_error if one was.
void check_portals_join_overlapping_neighbours(const std::vector<Disk>& disks, const CoverageDecomposition& out,
                                               const std::vector<std::pair<int, int>>& without_portal) {
  DisjointSets by_portals(disks.size());
  for (const Portal& p : out.portals) by_portals.join_into(p.cell_a, p.cell_b);
  std::vector<char> has_portal(disks.size(), 0);
  for (const Portal& p : out.portals)
    has_portal[static_cast<std::size_t>(p.cell_a)] = has_portal[static_cast<std::size_t>(p.cell_b)] = 1;
  for (const auto& [a, b] : without_portal) {  // the others are joined by their own portal
    // A station without portals has an empty cell (its disk is covered by others) or is a whole
    // disk touching none: no component of its own to compare.
    if (has_portal[static_cast<std::size_t>(a)] == 0 || has_portal[static_cast<std::size_t>(b)] == 0) continue;
    if (by_portals.find(a) != by_portals.find(b) &&
        disks_overlap(disks[static_cast<std::size_t>(a)], disks[static_cast<std::size_t>(b)])) {
      throw std::logic_error("decompose_coverage: overlapping disks " + std::to_string(a) + " and " +
                             std::to_string(b) + " share no chain of portals");
    }
  }
}

// Every site has a cell; one without portals is either the whole disk (its centre beats every
// neighbour: isolated) or empty (the disk is covered by others).
template <class Triangulation>
void mark_cells(const Triangulation& rt, const std::vector<Disk>& disks, CoverageDecomposition& out) {
  for (typename Triangulation::Vertex_handle v : rt.finite_vertex_handles()) {
    const auto c = static_cast<std::size_t>(v->info());
    out.has_cell[c] = 1;
    if (out.portal_offsets[c + 1] > out.portal_offsets[c]) continue;
    const Disk& d = disks[c];
    bool beats_all = true;
    if (rt.dimension() >= 1) {
      typename Triangulation::Vertex_circulator vc = rt.incident_vertices(v);
      const typename Triangulation::Vertex_circulator vdone = vc;
      if (vc != nullptr) {
        do {
          if (rt.is_infinite(vc)) continue;
          const Disk& o = disks[static_cast<std::size_t>(vc->info())];
          if ((d.center - o.center).squaredNorm() - o.radius * o.radius <= -d.radius * d.radius) beats_all = false;
        } while (++vc != vdone);
      }
    }
    out.isolated[c] = beats_all ? 1 : 0;
  }
}

// The portals, rows and cells of `out` (whose disks and representatives are set) from the
// triangulation `Regular` or, for equal radii, `Delaunay`.
template <class Triangulation>
void triangulate(const std::vector<Disk>& disks, CoverageDecomposition& out) {
  Triangulation rt;
  const std::size_t site_count = insert_sites(disks, out.representative, rt);
  remove_disks_inside_neighbours(disks, rt, out.representative);
  KeyedEdges<Triangulation> keyed = canonical_edges(rt, disks.size());
  PowerVertices vertices = shared_power_vertices(rt, keyed, disks);
  if (remove_cells_on_a_radical_axis(rt, vertices)) {
    keyed = canonical_edges(rt, disks.size());
    vertices = shared_power_vertices(rt, keyed, disks);
  }
  classify_power_vertices(rt, disks, vertices);
  const std::vector<std::pair<int, int>> without_portal = add_portals(rt, keyed, vertices, disks, site_count, out);
  lay_out_rows(rt, disks.size(), out);
  check_portals_join_overlapping_neighbours(disks, out, without_portal);
  mark_cells(rt, disks, out);
}

}  // namespace

CoverageDecomposition decompose_coverage(const std::vector<Disk>& disks) {
  validate(disks);
  CoverageDecomposition out;
  out.disks = disks;
  out.representative = representatives(disks);
  out.has_cell.assign(disks.size(), 0);
  out.isolated.assign(disks.size(), 0);
  const bool equal_radii =
      std::all_of(disks.begin(), disks.end(), [&](const Disk& d) { return d.radius == disks.front().radius; });
  if (equal_radii) {
    triangulate<Delaunay>(disks, out);
  } else {
    triangulate<Regular>(disks, out);
  }
  return out;
}

}  // namespace cellfly::geometry
