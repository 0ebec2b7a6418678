#pragma once

#include <span>

#include "cellfly/geometry/disk.hpp"

/// Rigorous numbers for one association sequence: the dual lower bound and a path's length,
/// evaluated with directed rounding (CGAL interval arithmetic under upward rounding), so that
/// the returned lower ends are below, and upper ends above, the exact real values on the given
/// doubles. See docs/certificates.md ("Rigorous bracket").
///
/// The problem: disks D_1..D_N (disks[0..N-1]), handover regions Lambda_n = D_n ∩ D_{n+1}
/// (n = 1..N-1), a path start = u_0, u_1..u_{N-1} (u_n in Lambda_n), u_N = goal. For any
/// y_1..y_N (one per leg) with |y_n| <= 1,
///   LB(y) = y_N . goal - y_1 . start + sum_{n=1..N-1} min_{u in Lambda_n} (y_n - y_{n+1}) . u
/// is at most the length of every such path (|b - a| >= y . (b - a) on every leg, summed).
namespace cellfly::geometry {

/// A lower bound on LB(y / M) with M = max(1, max_n |y_n|): when some |y_n| may exceed 1 in
/// interval terms the whole bound is divided by an upper bound of M (LB is positively
/// homogeneous), so the value is a valid lower bound on every path's length for any finite y.
/// Mathematically, lower bound <= LB(y / M) <= min path length (+inf when a region is empty).
/// Throws std::invalid_argument when y.size() != disks.size() or disks is empty.
double dual_lower_bound(const Vec2& start, const Vec2& goal, std::span<const Disk> disks, std::span<const Vec2> y);

/// A lower bound on min_{u in a ∩ b} c . u, with directed rounding: the value of the support
/// point of the lens in direction -c, rounded down; where the interval case test between "on
/// an arc" and "at a corner" cannot decide, the larger of the two arcs' disk minima (each a
/// valid lower bound, as the lens lies in both disks). `origin` is subtracted from the centres
/// first (exactly enclosed), the result is min over the lens of c . (u - origin).
double lens_linear_minimum_lower(const Disk& a, const Disk& b, const Vec2& c, const Vec2& origin = Vec2(0.0, 0.0));

/// The exact length sum |u_{n+1} - u_n| of a polyline enclosed: lower and upper ends of the
/// interval sum of interval square roots.
struct LengthEnclosure {
  double lower = 0.0;
  double upper = 0.0;
};
LengthEnclosure polyline_length_enclosure(std::span<const Vec2> points);

}  // namespace cellfly::geometry
