// Exact coverage of a segment by a union of closed disks (exact_coverage.hpp). Along
// p + t d, d = q - p, disk (c, r) holds the t with a t^2 + 2 b t + k <= 0, where a = |d|^2,
// b = d . (p - c), k = |p - c|^2 - r^2: the chord is [(-b - sqrt(D)) / a, (-b + sqrt(D)) / a]
// with D = b^2 - a k. Every disk shares a, so chord ends compare as their numerators
// x + s sqrt(y) (x = -b, y = D, s = -1, 0, +1) against each other and against 0 and a (the
// segment's ends). Each numerator is enclosed once in an interval (CGAL::Interval_nt under
// upward rounding); a comparison the enclosures cannot decide is done again in CORE::Expr on
// exact rationals, with the rounding mode restored. A double is a rational, so the verdict is
// the exact one for the given coordinates.

#include "cellfly/geometry/exact_coverage.hpp"

#include <CGAL/CORE_Expr.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace cellfly::geometry {

namespace {

using Interval = CGAL::Interval_nt_advanced;  // correct only while the rounding mode is upward
using Rat = CORE::BigRat;
using Real = CORE::Expr;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kViolationSamples = 32;  // sub-pieces per uncovered piece for the violation bound

// The exact coefficients of one disk along the segment, built on the first undecided comparison.
struct ExactDisk {
  Rat x;  // -b
  Rat y;  // D
};

// What the comparisons read: the segment, its disks, and their exact coefficients on demand.
class Context {
 public:
  Context(const Vec2& p, const Vec2& q, std::span<const Disk> disks)
      : p_(p), q_(q), disks_(disks), exact_(disks.size()) {}

  const Rat& a() {
    if (!a_) {
      const Rat dx = Rat(q_.x()) - Rat(p_.x());
      const Rat dy = Rat(q_.y()) - Rat(p_.y());
      a_ = dx * dx + dy * dy;
    }
    return *a_;
  }
  const ExactDisk& disk(std::size_t i) {
    if (!exact_[i]) {
      const Disk& d = disks_[i];
      const Rat dx = Rat(q_.x()) - Rat(p_.x());
      const Rat dy = Rat(q_.y()) - Rat(p_.y());
      const Rat mx = Rat(p_.x()) - Rat(d.center.x());
      const Rat my = Rat(p_.y()) - Rat(d.center.y());
      const Rat b = mx * dx + my * dy;
      const Rat r(d.radius);
      const Rat k = mx * mx + my * my - r * r;
      exact_[i] = ExactDisk{-b, b * b - a() * k};
    }
    return *exact_[i];
  }

 private:
  Vec2 p_;
  Vec2 q_;
  std::span<const Disk> disks_;
  std::optional<Rat> a_;
  std::vector<std::optional<ExactDisk>> exact_;
};

// A chord end's numerator, or one of the constants 0 and a (the parameters 0 and 1).
struct Root {
  enum Kind { Zero, One, Chord } kind = Zero;
  int disk = -1;
  int sign = 0;  // -1 entry, +1 exit, 0 a double root (tangency)
  double inf = 0.0;
  double sup = 0.0;  // enclosure of the numerator
};

Real exact_value(const Root& r, Context& ctx) {
  if (r.kind == Root::Zero) return Real(0);
  if (r.kind == Root::One) return Real(ctx.a());
  const ExactDisk& e = ctx.disk(static_cast<std::size_t>(r.disk));
  if (r.sign == 0) return Real(e.x);
  const Real root = CGAL::sqrt(Real(e.y));
  return r.sign > 0 ? Real(e.x) + root : Real(e.x) - root;
}

// Sign of u - v, exactly.
int compare(const Root& u, const Root& v, Context& ctx) {
  if (u.sup < v.inf) return -1;
  if (u.inf > v.sup) return 1;
  if (u.kind == v.kind && u.disk == v.disk && u.sign == v.sign) return 0;
  if (u.inf == u.sup && v.inf == v.sup) return 0;  // both enclosures are exact, and equal
  if (u.kind == Root::Chord && v.kind == Root::Chord && u.disk == v.disk) return u.sign < v.sign ? -1 : 1;
  const Real a = exact_value(u, ctx);
  const Real b = exact_value(v, ctx);
  return a < b ? -1 : (b < a ? 1 : 0);
}

struct Chord {
  Root lo;
  Root hi;
};

int sign_of(const Interval& v) {
  if (v.inf() > 0.0) return 1;
  if (v.sup() < 0.0) return -1;
  if (v.inf() == 0.0 && v.sup() == 0.0) return 0;
  return 2;  // undecided
}

int sign_of(const Rat& v) { return CORE::sign(v); }

// The parameter of a chord end, approximately: from its enclosure where that is narrow, else
// (cancellation near a tangency or at a short segment) from the exact value. Call with the
// rounding mode restored.
double approx_t(const Root& r, Context& ctx, double a_lo, double a_mid) {
  if (r.kind == Root::Zero) return 0.0;
  if (r.kind == Root::One) return 1.0;
  if (r.sup - r.inf <= 1e-14 * a_lo) return std::clamp(0.5 * (r.inf + r.sup) / a_mid, 0.0, 1.0);
  return std::clamp(CGAL::to_double(exact_value(r, ctx) / Real(ctx.a())), 0.0, 1.0);
}

// Upper bound on the largest distance from the union of `disks` of a point of pq with
// parameter in [t_lo, t_hi] (doubles, any order-preserving enclosure of the piece): the distance
// is 1-Lipschitz, so between samples X_j, X_{j+1} it is at most (d_j + d_{j+1} + |X_j X_{j+1}|) / 2
// with d_j an upper bound at X_j. Runs under upward rounding.
double violation_bound(const Vec2& p, const Vec2& q, std::span<const Disk> disks, double t_lo, double t_hi) {
  if (disks.empty()) return kInf;
  const Interval px(p.x());
  const Interval py(p.y());
  const Interval dx = Interval(q.x()) - px;
  const Interval dy = Interval(q.y()) - py;
  const Interval len = CGAL::sqrt(CGAL::square(dx) + CGAL::square(dy));
  auto distance_at = [&](double t) {
    const Interval x = px + Interval(t) * dx;
    const Interval y = py + Interval(t) * dy;
    double best = kInf;
    for (const Disk& d : disks) {
      const Interval e =
          CGAL::sqrt(CGAL::square(x - Interval(d.center.x())) + CGAL::square(y - Interval(d.center.y()))) -
          Interval(d.radius);
      best = std::min(best, e.sup());
    }
    return std::max(best, 0.0);
  };
  const int m = t_hi > t_lo ? kViolationSamples : 0;
  double prev_t = t_lo;
  double prev_d = distance_at(t_lo);
  double bound = prev_d;
  for (int j = 1; j <= m; ++j) {
    const double t = j == m ? t_hi : t_lo + (t_hi - t_lo) * (static_cast<double>(j) / m);
    const double d = distance_at(t);
    const double h = ((Interval(t) - Interval(prev_t)) * len).sup();
    bound = std::max(bound, (prev_d + d + h) * 0.5);
    prev_t = t;
    prev_d = d;
  }
  return bound;
}

}  // namespace

bool in_closed_disk_exactly(const Vec2& p, const Disk& d) {
  {
    // Double arithmetic decides it when |p - c|^2 - r^2 is far from 0: its error is below
    // 8 eps (|p - c|^2 + r^2), and the margin here is 1e-13 of that.
    const double dx = p.x() - d.center.x();
    const double dy = p.y() - d.center.y();
    const double q = dx * dx + dy * dy;
    const double r2 = d.radius * d.radius;
    const double margin = 1e-13 * (q + r2);
    if (std::isfinite(margin) && margin > 1e-290) {
      if (q - r2 < -margin) return true;
      if (q - r2 > margin) return false;
    }
  }
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const Interval e = CGAL::square(Interval(p.x()) - Interval(d.center.x())) +
                       CGAL::square(Interval(p.y()) - Interval(d.center.y())) - CGAL::square(Interval(d.radius));
    const int s = sign_of(e);
    if (s != 2) return s <= 0;
  }
  const Rat ex = Rat(p.x()) - Rat(d.center.x());
  const Rat ey = Rat(p.y()) - Rat(d.center.y());
  const Rat r(d.radius);
  return sign_of(ex * ex + ey * ey - r * r) <= 0;
}

SegmentCoverage exact_segment_coverage(const Vec2& p, const Vec2& q, std::span<const Disk> disks) {
  SegmentCoverage out;
  const double length = (q - p).norm();
  if (p == q) {
    for (const Disk& d : disks) {
      if (in_closed_disk_exactly(p, d)) {
        out.covered = true;
        return out;
      }
    }
    UncoveredPiece piece{0.0, 1.0, true, true, 0.0};
    {
      CGAL::Protect_FPU_rounding<true> upward;
      piece.max_violation_m = violation_bound(p, q, disks, 0.0, 0.0);
    }
    out.uncovered.push_back(piece);
    out.first_uncovered = 0.0;
    out.max_violation_m = piece.max_violation_m;
    return out;
  }

  Context ctx(p, q, disks);
  // Enclosures of every chord (upward rounding), the exact sign of D where they cannot tell.
  struct Pending {
    int disk;
    Interval x;
    Interval disc;
    int disc_sign;
  };
  std::vector<Pending> pending;
  pending.reserve(disks.size());
  Root zero{Root::Zero, -1, 0, 0.0, 0.0};
  Root one{Root::One, -1, 0, 0.0, 0.0};
  double a_mid = 0.0;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const Interval px(p.x());
    const Interval py(p.y());
    const Interval dx = Interval(q.x()) - px;
    const Interval dy = Interval(q.y()) - py;
    const Interval a = CGAL::square(dx) + CGAL::square(dy);
    one.inf = a.inf();
    one.sup = a.sup();
    a_mid = 0.5 * (a.inf() + a.sup());
    for (std::size_t i = 0; i < disks.size(); ++i) {
      const Disk& d = disks[i];
      const Interval mx = px - Interval(d.center.x());
      const Interval my = py - Interval(d.center.y());
      const Interval b = mx * dx + my * dy;
      const Interval k = CGAL::square(mx) + CGAL::square(my) - CGAL::square(Interval(d.radius));
      const Interval disc = CGAL::square(b) - a * k;
      pending.push_back({static_cast<int>(i), -b, disc, sign_of(disc)});
    }
  }
  for (Pending& e : pending) {
    if (e.disc_sign == 2) e.disc_sign = sign_of(ctx.disk(static_cast<std::size_t>(e.disk)).y);
  }
  std::vector<Chord> chords;
  chords.reserve(pending.size());
  {
    CGAL::Protect_FPU_rounding<true> upward;
    for (const Pending& e : pending) {
      if (e.disc_sign < 0) continue;
      if (e.disc_sign == 0) {
        chords.push_back(
            {{Root::Chord, e.disk, 0, e.x.inf(), e.x.sup()}, {Root::Chord, e.disk, 0, e.x.inf(), e.x.sup()}});
        continue;
      }
      const Interval root = CGAL::sqrt(Interval(std::max(0.0, e.disc.inf()), std::max(0.0, e.disc.sup())));
      const Interval lo = e.x - root;
      const Interval hi = e.x + root;
      chords.push_back({{Root::Chord, e.disk, -1, lo.inf(), lo.sup()}, {Root::Chord, e.disk, 1, hi.inf(), hi.sup()}});
    }
  }
  // Clip to [0, a] (the segment), dropping chords that miss it.
  std::vector<Chord> clipped;
  clipped.reserve(chords.size());
  for (const Chord& c : chords) {
    if (compare(c.lo, one, ctx) > 0 || compare(c.hi, zero, ctx) < 0) continue;
    clipped.push_back({compare(c.lo, zero, ctx) < 0 ? zero : c.lo, compare(c.hi, one, ctx) > 0 ? one : c.hi});
  }
  std::sort(clipped.begin(), clipped.end(),
            [&](const Chord& u, const Chord& v) { return compare(u.lo, v.lo, ctx) < 0; });

  // Sweep: gaps between the covered prefix and the next chord.
  struct Gap {
    Root lo;
    Root hi;
    bool lo_closed;
    bool hi_closed;
  };
  std::vector<Gap> gaps;
  if (clipped.empty()) {
    gaps.push_back({zero, one, true, true});
  } else {
    if (compare(clipped.front().lo, zero, ctx) > 0) gaps.push_back({zero, clipped.front().lo, true, false});
    Root reach = clipped.front().hi;
    for (std::size_t i = 1; i < clipped.size(); ++i) {
      if (compare(clipped[i].lo, reach, ctx) > 0) gaps.push_back({reach, clipped[i].lo, false, false});
      if (compare(clipped[i].hi, reach, ctx) > 0) reach = clipped[i].hi;
    }
    if (compare(reach, one, ctx) < 0) gaps.push_back({reach, one, false, true});
  }
  out.covered = gaps.empty();
  if (out.covered) return out;

  std::vector<UncoveredPiece> pieces;
  for (const Gap& g : gaps) {
    UncoveredPiece piece;
    piece.lo = approx_t(g.lo, ctx, one.inf, a_mid);
    piece.hi = approx_t(g.hi, ctx, one.inf, a_mid);
    piece.lo_closed = g.lo_closed;
    piece.hi_closed = g.hi_closed;
    out.uncovered_length += (piece.hi - piece.lo) * length;
    pieces.push_back(piece);
  }
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const Interval a_interval(one.inf, one.sup);
    for (std::size_t i = 0; i < gaps.size(); ++i) {
      const Gap& g = gaps[i];
      // A parameter enclosure of the piece, for the bound.
      const double t_lo =
          g.lo.kind == Root::Zero ? 0.0 : std::max(0.0, (Interval(g.lo.inf, g.lo.sup) / a_interval).inf());
      const double t_hi =
          g.hi.kind == Root::One ? 1.0 : std::min(1.0, (Interval(g.hi.inf, g.hi.sup) / a_interval).sup());
      pieces[i].max_violation_m = violation_bound(p, q, disks, t_lo, std::max(t_lo, t_hi));
      out.max_violation_m = std::max(out.max_violation_m, pieces[i].max_violation_m);
    }
  }
  out.uncovered = std::move(pieces);
  out.first_uncovered = out.uncovered.front().lo;
  return out;
}

}  // namespace cellfly::geometry
