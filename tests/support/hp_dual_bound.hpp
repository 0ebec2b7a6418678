#pragma once

// The dual bound and path lengths recomputed in 50-digit binary floating point
// (Boost.Multiprecision cpp_bin_float_50), written independently of the library's routine: the
// lens minimum by the textbook case split (arc point of either disk if it lies in the other,
// else the better of the two circle intersection points), in the original coordinates, with y
// scaled by max(1, max |y_n|). Its own error is about 1e-48 relative to the coordinates.

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <algorithm>
#include <vector>

#include "cellfly/geometry/disk.hpp"

namespace cellfly::testing::hp {

using Real = boost::multiprecision::cpp_bin_float_50;

struct P {
  Real x;
  Real y;
};

inline P of(const geometry::Vec2& v) { return {Real(v.x()), Real(v.y())}; }
inline P operator-(const P& a, const P& b) { return {a.x - b.x, a.y - b.y}; }
inline P operator+(const P& a, const P& b) { return {a.x + b.x, a.y + b.y}; }
inline P operator*(const Real& s, const P& a) { return {s * a.x, s * a.y}; }
inline Real dot(const P& a, const P& b) { return a.x * b.x + a.y * b.y; }
inline Real norm(const P& a) { return sqrt(dot(a, a)); }

/// min over the intersection of disks (A, ra) and (B, rb) of c . u.
inline Real lens_minimum(const P& c, const P& A, const Real& ra, const P& B, const Real& rb) {
  const Real cn = norm(c);
  if (cn == 0) return Real(0);
  const P toward = (Real(-1) / cn) * c;
  const Real d0 = norm(B - A);
  // Nested (or the same) disks: the lens is the smaller disk.
  if (d0 + rb <= ra) return dot(c, B + rb * toward);
  if (d0 + ra <= rb) return dot(c, A + ra * toward);
  const P ea = A + ra * toward;
  if (dot(ea - B, ea - B) <= rb * rb) return dot(c, ea);
  const P eb = B + rb * toward;
  if (dot(eb - A, eb - A) <= ra * ra) return dot(c, eb);
  const P D = B - A;
  const Real d = norm(D);
  const Real x = (d * d + ra * ra - rb * rb) / (2 * d);
  Real h2 = ra * ra - x * x;
  if (h2 < 0) h2 = 0;
  const Real h = sqrt(h2);
  const P e = (Real(1) / d) * D;
  const P perp{-e.y, e.x};
  const P p1 = A + x * e + h * perp;
  const P p2 = A + x * e - h * perp;
  return std::min(dot(c, p1), dot(c, p2));
}

/// LB(y / max(1, max |y_n|)) for the sequence start -> disks -> goal.
inline Real dual_bound(const geometry::Vec2& start, const geometry::Vec2& goal,
                       const std::vector<geometry::Disk>& disks, const std::vector<geometry::Vec2>& y) {
  Real m = 1;
  for (const auto& v : y) m = std::max(m, norm(of(v)));
  std::vector<P> yy;
  for (const auto& v : y) yy.push_back((Real(1) / m) * of(v));
  Real lb = dot(yy.back(), of(goal)) - dot(yy.front(), of(start));
  for (std::size_t n = 0; n + 1 < disks.size(); ++n) {
    lb += lens_minimum(yy[n] - yy[n + 1], of(disks[n].center), Real(disks[n].radius), of(disks[n + 1].center),
                       Real(disks[n + 1].radius));
  }
  return lb;
}

inline Real length(const std::vector<geometry::Vec2>& points) {
  Real total = 0;
  for (std::size_t n = 1; n < points.size(); ++n) total += norm(of(points[n]) - of(points[n - 1]));
  return total;
}

/// Whether every handover point u_n lies in both its disks (and so every leg in its disk), exactly
/// up to the 50-digit evaluation.
inline bool strictly_feasible(const geometry::Vec2& start, const geometry::Vec2& goal,
                              const std::vector<geometry::Disk>& disks, const std::vector<geometry::Vec2>& points) {
  if (points.size() != disks.size() + 1 || points.front() != start || points.back() != goal) return false;
  auto in = [](const geometry::Vec2& p, const geometry::Disk& d) {
    const P q = of(p) - of(d.center);
    return dot(q, q) <= Real(d.radius) * Real(d.radius);
  };
  for (std::size_t n = 0; n < disks.size(); ++n) {
    if (!in(points[n], disks[n]) || !in(points[n + 1], disks[n])) return false;
  }
  return true;
}

}  // namespace cellfly::testing::hp
