// The only translation unit of the decomposition that sees CGAL: a regular triangulation with
// exact predicates gives the power diagram's adjacency; everything else is double arithmetic.
#include "cellfly/geometry/coverage_decomposition.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "cellfly/geometry/circle_intersection.hpp"

namespace cellfly::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel,
                                                               CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
using FaceBase = CGAL::Regular_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Regular = CGAL::Regular_triangulation_2<Kernel, Tds>;

constexpr double kInf = std::numeric_limits<double>::infinity();

void validate(const std::vector<Disk>& disks) {
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const Disk& d = disks[i];
    if (!std::isfinite(d.center.x()) || !std::isfinite(d.center.y()) || !std::isfinite(d.radius) ||
        d.radius < 0.0) {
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
      if (rep[static_cast<std::size_t>(b)] == b &&
          intersect_circles(da, db).relation == CircleRelation::Coincident) {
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
  Vec2 along;     // foot - centre a
  double x = 0;   // signed distance from centre a to the foot

  RadicalAxis(const Disk& a, const Disk& b) {
    const Vec2 delta = b.center - a.center;
    const double d = delta.norm();
    const Vec2 dir = delta / d;
    x = (d * d + a.radius * a.radius - b.radius * b.radius) / (2.0 * d);
    along = dir * x;
    foot = a.center + along;
    left = Vec2(-dir.y(), dir.x());
  }

  // Parameter of the point of the axis with equal power to a and c: the power vertex of the
  // triangle (a, b, c). Computed relative to centre a for precision.
  [[nodiscard]] double power_vertex(const Disk& a, const Disk& c) const {
    const Vec2 w = c.center - a.center;
    const double rhs = 0.5 * (w.squaredNorm() + a.radius * a.radius - c.radius * c.radius) - along.dot(w);
    const double den = left.dot(w);
    if (den == 0.0) return rhs >= 0.0 ? kInf : -kInf;
    return rhs / den;
  }
};

// The portal of neighbours a, b whose power edge spans axis parameters [t_lo, t_hi].
bool make_portal(const std::vector<Disk>& disks, int a, int b, double t_lo, double t_hi, Portal& out) {
  const Disk& da = disks[static_cast<std::size_t>(a)];
  const Disk& db = disks[static_cast<std::size_t>(b)];
  const double tol = slack(da.radius) + slack(db.radius);
  const CircleIntersection cs = intersect_circles(da, db);
  out.cell_a = a;
  out.cell_b = b;
  if (cs.relation == CircleRelation::ExternalTangent || cs.relation == CircleRelation::InternalTangent) {
    // The portal can only be the touching point, which lies on the axis at about t = 0.
    if (t_lo > tol || t_hi < -tol) return false;
    out.end0 = out.end1 = cs.points[0];
    out.corner0 = out.corner1 = true;
    return true;
  }
  if (cs.relation != CircleRelation::Crossing) return false;
  const RadicalAxis axis(da, db);
  const double h = std::sqrt(std::max(0.0, da.radius * da.radius - axis.x * axis.x));
  // Ends clipped by the chord are circle crossings (corners); by the power edge, power vertices.
  // Near-ties count as corners: an extra bend point is harmless, a missing one is not.
  out.corner1 = t_hi >= h - tol;
  out.corner0 = t_lo <= -h + tol;
  const double hi = out.corner1 ? h : t_hi;
  const double lo = out.corner0 ? -h : t_lo;
  out.end1 = out.corner1 ? cs.points[0] : Vec2(axis.foot + hi * axis.left);
  out.end0 = out.corner0 ? cs.points[1] : Vec2(axis.foot + lo * axis.left);
  if (lo > hi + tol) return false;
  if (lo > hi || hi - lo <= tol) {
    // Zero length: a power vertex on the chord's end (touching cells) or a degenerate edge
    // of cocircular sites inside the coverage (no connection of its own: dropped).
    if (!out.corner0 && !out.corner1) return false;
    const Vec2 p = out.corner1 ? out.end1 : out.end0;
    out.end0 = out.end1 = p;
    out.corner0 = out.corner1 = true;
  }
  return true;
}

}  // namespace

std::size_t CoverageDecomposition::memory_bytes() const {
  return disks.capacity() * sizeof(Disk) + representative.capacity() * sizeof(int) +
         has_cell.capacity() + portals.capacity() * sizeof(Portal) +
         (portal_offsets.capacity() + portal_ids.capacity()) * sizeof(int);
}

CoverageDecomposition decompose_coverage(const std::vector<Disk>& disks) {
  validate(disks);
  CoverageDecomposition out;
  out.disks = disks;
  out.representative = representatives(disks);
  out.has_cell.assign(disks.size(), 0);

  std::vector<std::pair<Regular::Weighted_point, int>> sites;
  sites.reserve(disks.size());
  for (std::size_t i = 0; i < disks.size(); ++i) {
    if (out.representative[i] != static_cast<int>(i)) continue;
    const Disk& d = disks[i];
    sites.emplace_back(Regular::Weighted_point(Regular::Bare_point(d.center.x(), d.center.y()),
                                               d.radius * d.radius),
                       static_cast<int>(i));
  }
  Regular rt;
  rt.insert(sites.begin(), sites.end());
  for (Regular::Vertex_handle v : rt.finite_vertex_handles()) {
    out.has_cell[static_cast<std::size_t>(v->info())] = 1;
  }

  for (const Regular::Edge& e : rt.finite_edges()) {
    const Regular::Face_handle f = e.first;
    const int i = e.second;
    const int a = f->vertex(Regular::ccw(i))->info();
    const int b = f->vertex(Regular::cw(i))->info();
    double t_lo = -kInf;
    double t_hi = kInf;
    if (rt.dimension() == 2) {
      const RadicalAxis axis(disks[static_cast<std::size_t>(a)], disks[static_cast<std::size_t>(b)]);
      const Regular::Vertex_handle left = f->vertex(i);
      const Regular::Vertex_handle right = rt.mirror_vertex(f, i);
      if (!rt.is_infinite(left)) {
        t_hi = axis.power_vertex(disks[static_cast<std::size_t>(a)], disks[static_cast<std::size_t>(left->info())]);
      }
      if (!rt.is_infinite(right)) {
        t_lo = axis.power_vertex(disks[static_cast<std::size_t>(a)], disks[static_cast<std::size_t>(right->info())]);
      }
    }
    Portal p;
    if (make_portal(disks, a, b, t_lo, t_hi, p)) out.portals.push_back(p);
  }

  // Cell -> portals, compressed rows.
  out.portal_offsets.assign(disks.size() + 1, 0);
  for (const Portal& p : out.portals) {
    ++out.portal_offsets[static_cast<std::size_t>(p.cell_a) + 1];
    ++out.portal_offsets[static_cast<std::size_t>(p.cell_b) + 1];
  }
  for (std::size_t i = 0; i < disks.size(); ++i) out.portal_offsets[i + 1] += out.portal_offsets[i];
  out.portal_ids.assign(static_cast<std::size_t>(out.portal_offsets.back()), -1);
  std::vector<int> fill(out.portal_offsets.begin(), out.portal_offsets.end() - 1);
  for (std::size_t k = 0; k < out.portals.size(); ++k) {
    for (int c : {out.portals[k].cell_a, out.portals[k].cell_b}) {
      out.portal_ids[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = static_cast<int>(k);
    }
  }
  return out;
}

}  // namespace cellfly::geometry
