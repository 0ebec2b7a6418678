// The dual lower bound and path lengths with directed rounding (geometry/dual_bound.hpp). Every
// quantity is a CGAL interval evaluated under upward rounding, so it encloses the exact real
// value on the input doubles; a bound reports the lower end. The case decision of a lens minimum
// is made only when the intervals decide it; otherwise the value falls back to a quantity that
// is a lower bound in every case. The argument is written out in docs/certificates.md.

#include "cellfly/geometry/dual_bound.hpp"

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cellfly::geometry {

namespace {

using I = CGAL::Interval_nt_advanced;  // correct only while the rounding mode is upward

constexpr double kInf = std::numeric_limits<double>::infinity();

struct IV {
  I x;
  I y;
};

IV sub(const IV& a, const IV& b) { return {a.x - b.x, a.y - b.y}; }
I dot(const IV& a, const IV& b) { return a.x * b.x + a.y * b.y; }
I norm2(const IV& a) { return CGAL::square(a.x) + CGAL::square(a.y); }
IV point(const Vec2& p) { return {I(p.x()), I(p.y())}; }

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// The interval square root without changing the rounding mode (CGAL's switches to downward
// and back for the lower end, twice per call, which dominated the cost): under upward
// rounding sqrt(x) rounds up, and the double just below that is below the exact root.
// A lower end that is not positive gives 0 (tangency, or roundoff below zero).
I sqrt_up_only(const I& x) {
  double lo = 0.0;
  if (x.inf() > 0.0) {
    const double up = CGAL::IA_sqrt_up(x.inf());
    lo = std::bit_cast<double>(std::bit_cast<std::uint64_t>(up) - 1u);  // up > 0, finite
  }
  return I(lo, CGAL::IA_sqrt_up(x.sup()));
}

// min over A ∩ B of c . u, A and B given relative to the origin (as intervals), rounded down.
//
// Exactly: with |c| > 0, let e_A = A - r_A c/|c| be the point of disk A minimising c . u (value
// a = c.A - r_A |c|) and e_B likewise (value b). The lens lies in both disks, so min >= a and
// min >= b always. By the KKT conditions of the two-constraint problem the minimiser is e_A when
// e_A lies in B (min = a), e_B when e_B lies in A (min = b), and otherwise a corner (an
// intersection point of the circles; they exist because a non-empty lens whose minimiser is on
// neither arc is not nested). Corners are points of the lens: the smaller corner value is then
// the minimum. So:
//   - unless both "e_A not in B" and "e_B not in A" are certain, max(a, b) rounded down is
//     valid;
//   - when both are certain, the minimum is the smaller corner value, enclosed below (and max(a,
//     b) stays valid as well, the larger of two lower bounds is kept).
double lens_lower(const IV& c, const IV& A, double ra, const IV& B, double rb) {
  const I c2 = norm2(c);
  if (c2.sup() == 0.0) return 0.0;  // c = 0 exactly
  const I cn = sqrt_up_only(c2);
  const I cA = dot(c, A);
  const I a = cA - ra * cn;
  const I b = dot(c, B) - rb * cn;
  const double on_arcs = std::max(a.inf(), b.inf());
  if (!(c2.inf() > 0.0)) return on_arcs;  // direction undetermined: the disk minima only
  const IV D = sub(B, A);
  const I d2 = norm2(D);
  const I ra2 = CGAL::square(I(ra));
  const I rb2 = CGAL::square(I(rb));
  const I cD = dot(c, D);
  // |e_A - g_B|^2 <= r_B^2  <=>  |c| (d^2 + r_A^2 - r_B^2) + 2 r_A (c.D) <= 0 (times |c| > 0),
  // and |e_B - g_A|^2 <= r_A^2  <=>  |c| (d^2 + r_B^2 - r_A^2) - 2 r_B (c.D) <= 0.
  const I k = d2 + ra2 - rb2;
  const bool a_out = (cn * k + 2.0 * ra * cD).inf() > 0.0;
  if (!a_out) return on_arcs;
  const bool b_out = (cn * (d2 + rb2 - ra2) - 2.0 * rb * cD).inf() > 0.0;
  if (!b_out) return on_arcs;
  // Corners: g_A + t D ± g D_perp with t = k / (2 d^2), g = sqrt(4 r_A^2 d^2 - k^2) / (2 d^2).
  // The smaller of the two values c . corner is c.g_A + (k (c.D) - sqrt(disc) |c.D_perp|) / (2 d^2).
  if (!(d2.inf() > 0.0)) return on_arcs;
  const I disc = 4.0 * ra2 * d2 - CGAL::square(k);
  if (disc.sup() < 0.0) return on_arcs;  // no corner: the lens is empty (an infeasible sequence)
  const I c_perp = c.y * D.x - c.x * D.y;
  // The lower end of c.g_A + num / q, num = k (c.D) - sqrt(disc) |c.D_perp|, q = 2 d^2 > 0, in
  // scalar steps under upward rounding (no branch on signs; CGAL's abs and division branch):
  //   num >= (k c.D)_lo - P with P = sqrt(disc)_hi * max|c.D_perp| rounded up, so
  //   num >= -nn with nn = P - (k c.D)_lo rounded up; num / q >= -max(nn / q_lo, nn / q_hi)
  //   (each quotient rounded up); the sum with (c.g_A)_lo is rounded down as -(x - y) upward.
  // A negative lower end of disc is tangency: its square root's upper end is what enters.
  const double abs_perp = std::max(-c_perp.inf(), c_perp.sup());
  const double sqrt_disc = CGAL::IA_sqrt_up(disc.sup());
  const double nn = CGAL::IA_opacify(CGAL::IA_opacify(sqrt_disc * abs_perp) - (k * cD).inf());
  const I q = 2.0 * d2;
  const double quotient = std::max(CGAL::IA_opacify(nn / q.inf()), CGAL::IA_opacify(nn / q.sup()));
  const double corner = -CGAL::IA_opacify(quotient - cA.inf());
  return std::max(on_arcs, corner);
}

}  // namespace

double dual_lower_bound(const Vec2& start, const Vec2& goal, std::span<const Disk> disks, std::span<const Vec2> y) {
  const std::size_t n_disks = disks.size();
  if (n_disks == 0) throw std::invalid_argument("dual_lower_bound: empty sequence");
  if (y.size() != n_disks) throw std::invalid_argument("dual_lower_bound: y needs one vector per leg");
  if (!finite(start) || !finite(goal)) return -kInf;
  for (const Vec2& v : y) {
    if (!finite(v)) return -kInf;
  }
  for (const Disk& d : disks) {
    if (!finite(d.center) || !std::isfinite(d.radius)) return -kInf;
  }
  CGAL::Protect_FPU_rounding<true> upward;
  // Relative to the start (the bound is translation invariant: the lens terms' shifts sum to
  // (y_1 - y_N) . start), which keeps the products small far from the origin.
  const IV s = point(start);
  // [m2_lo, m2_hi] encloses max(1, max_n |y_n|^2).
  double m2_lo = 1.0;
  double m2_hi = 1.0;
  auto note_norm = [&](const IV& v) {
    const I n2 = norm2(v);
    m2_lo = std::max(m2_lo, n2.inf());
    m2_hi = std::max(m2_hi, n2.sup());
  };
  IV prev = point(y[0]);
  note_norm(prev);
  const IV g = sub(point(goal), s);
  I total(0.0);
  IV A = sub(point(disks[0].center), s);
  for (std::size_t n = 0; n + 1 < n_disks; ++n) {
    const IV next = point(y[n + 1]);
    note_norm(next);
    const IV B = sub(point(disks[n + 1].center), s);
    total += I(lens_lower(sub(prev, next), A, disks[n].radius, B, disks[n + 1].radius));
    prev = next;
    A = B;
  }
  total += dot(prev, g);
  double lower = total.inf();
  if (m2_hi > 1.0) {
    // LB(y / M) = LB(y) / M for M = max(1, max |y_n|) (LB is positively homogeneous), and y / M
    // has every norm <= 1. M is enclosed in sqrt([m2_lo, m2_hi]); the interval quotient's lower
    // end is below LB(y) / M whatever the sign of LB(y).
    lower = (I(lower) / sqrt_up_only(I(m2_lo, m2_hi))).inf();
  }
  return lower;
}

double lens_linear_minimum_lower(const Disk& a, const Disk& b, const Vec2& c, const Vec2& origin) {
  if (!finite(c) || !finite(a.center) || !finite(b.center) || !finite(origin)) return -kInf;
  CGAL::Protect_FPU_rounding<true> upward;
  const IV o = point(origin);
  return lens_lower(point(c), sub(point(a.center), o), a.radius, sub(point(b.center), o), b.radius);
}

LengthEnclosure polyline_length_enclosure(std::span<const Vec2> points) {
  CGAL::Protect_FPU_rounding<true> upward;
  I total(0.0);
  for (std::size_t n = 1; n < points.size(); ++n) {
    total += sqrt_up_only(norm2(sub(point(points[n]), point(points[n - 1]))));
  }
  return {total.inf(), total.sup()};
}

}  // namespace cellfly::geometry
