#include "cellfly/verify/handover_snap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "cellfly/geometry/lens.hpp"

namespace cellfly::verify {

namespace {

double local_length(const Vec2& p, const Vec2& u, const Vec2& q) { return (u - p).norm() + (q - u).norm(); }

double rounding(double length, double scale) {
  return 16.0 * std::numeric_limits<double>::epsilon() * (length + scale);
}

// The lens point minimising |u - p| + |u - q| nearest to `u`, or nothing (see the header).
std::optional<Vec2> block_minimiser(const geometry::Lens& lens, const Vec2& p, const Vec2& q, const Vec2& u) {
  if (const std::optional<geometry::Interval> chord = lens.clip(p, q); chord && !chord->empty()) {
    const Vec2 d = q - p;
    const double d2 = d.squaredNorm();
    const double s = d2 > 0.0 ? (u - p).dot(d) / d2 : 0.0;
    return Vec2(p + std::clamp(s, chord->lo, chord->hi) * d);
  }
  const geometry::CircleIntersection c = lens.corners();
  if (c.count == 0) return std::nullopt;
  Vec2 best = c.points[0];
  if (c.count == 2 && local_length(p, c.points[1], q) < local_length(p, best, q)) best = c.points[1];
  return best;
}

geometry::Lens lens_of(const SequenceProblem& problem, std::size_t n) {
  return {problem.disks[n - 1], problem.disks[n]};
}

// Step 1: a point near a corner of its lens whose neighbours' segment misses the lens moves
// onto that corner (its block minimiser).
int snap_corners(const SequenceProblem& problem, std::vector<Vec2>& points, double near, double scale,
                 std::vector<char>& anchor) {
  int moves = 0;
  for (std::size_t n = 1; n + 1 < points.size(); ++n) {
    const geometry::Lens lens = lens_of(problem, n);
    const geometry::CircleIntersection c = lens.corners();
    if (c.count == 0) continue;
    for (int k = 0; k < c.count; ++k) {
      if ((points[n] - c.points[k]).norm() > near) continue;
      const std::optional<geometry::Interval> chord = lens.clip(points[n - 1], points[n + 1]);
      if (chord && !chord->empty()) continue;  // collinear through the lens: not a turning point
      const double before = local_length(points[n - 1], points[n], points[n + 1]);
      if (local_length(points[n - 1], c.points[k], points[n + 1]) > before + rounding(before, scale)) continue;
      moves += points[n] == c.points[k] ? 0 : 1;
      points[n] = c.points[k];
      anchor[n] = 1;
    }
  }
  return moves;
}

// Step 2: between consecutive anchors (start, goal, corners, points next to a vanished leg or
// with a clear bend) every point moves to its projection onto the anchors' segment, when all
// the projections lie in their lenses and the stretch gets no longer.
int straighten(const SequenceProblem& problem, std::vector<Vec2>& points, double vanish, double scale,
               std::vector<char>& anchor) {
  const std::size_t last = points.size() - 1;
  for (std::size_t n = 1; n < last; ++n) {
    const Vec2 in = points[n] - points[n - 1];
    const Vec2 out = points[n + 1] - points[n];
    if (in.norm() <= vanish || out.norm() <= vanish) {
      anchor[n] = 1;
    } else if ((out.normalized() - in.normalized()).norm() > 1e-4) {
      anchor[n] = 1;
    }
  }
  int moves = 0;
  std::size_t a = 0;
  while (a < last) {
    std::size_t b = a + 1;
    while (!anchor[b]) ++b;
    if (b > a + 1) {
      const Vec2 p = points[a];
      const Vec2 d = points[b] - p;
      const double d2 = d.squaredNorm();
      std::vector<Vec2> moved(points.begin() + static_cast<long>(a), points.begin() + static_cast<long>(b) + 1);
      bool ok = d2 > 0.0;
      double previous = 0.0;  // parameters must not go backwards along the segment
      for (std::size_t n = a + 1; ok && n < b; ++n) {
        const std::optional<geometry::Interval> chord = lens_of(problem, n).clip(p, points[b]);
        ok = chord && !chord->empty() && chord->hi >= previous;
        if (!ok) break;
        const double s = std::clamp((points[n] - p).dot(d) / d2, std::max(chord->lo, previous), chord->hi);
        moved[n - a] = p + s * d;
        previous = s;
      }
      if (ok) {
        std::vector<Vec2> before(points.begin() + static_cast<long>(a), points.begin() + static_cast<long>(b) + 1);
        const double old_length = core::polyline_length(before);
        if (core::polyline_length(moved) <= old_length + rounding(old_length, scale)) {
          for (std::size_t n = a + 1; n < b; ++n) {
            moves += points[n] == moved[n - a] ? 0 : 1;
            points[n] = moved[n - a];
          }
        }
      }
    }
    a = b;
  }
  return moves;
}

// Step 4: a run of coincident handover points u_i..u_j (a vanished leg) that touches one
// circle only: the touch point slides along that circle to the minimiser of
// |u - u_{i-1}| + |u - u_{j+1}| (bisection on the angle, within 1e-5 rad), kept when
// it stays in every lens of the run and the path gets no longer.
int refine_touches(const SequenceProblem& problem, std::vector<Vec2>& points, double vanish, double scale) {
  int moves = 0;
  const std::size_t last = points.size() - 1;
  std::size_t i = 1;
  while (i < last) {
    std::size_t j = i;
    while (j + 1 < last && (points[j + 1] - points[i]).norm() <= vanish) ++j;
    if (j > i && (points[i] - points[i - 1]).norm() > vanish && (points[j + 1] - points[j]).norm() > vanish) {
      const Vec2 p = points[i - 1];
      const Vec2 q = points[j + 1];
      const Vec2 u = points[i];
      auto in_run = [&](const Vec2& v) {
        for (std::size_t n = i; n <= j; ++n) {
          if (!lens_of(problem, n).contains(v)) return false;
        }
        return true;
      };
      const double before = local_length(p, u, q);
      // A corner of any two of the run's disks next to u: the run bends there.
      bool cornered = false;
      for (std::size_t a = i - 1; a <= j && !cornered; ++a) {
        for (std::size_t b = a + 1; b <= j && !cornered; ++b) {
          const geometry::CircleIntersection c = geometry::intersect_circles(problem.disks[a], problem.disks[b]);
          for (int k = 0; k < c.count && !cornered; ++k) {
            const Vec2 v = c.points[k];
            if ((v - u).norm() > 1e-6 * scale || !in_run(v)) continue;
            if (local_length(p, v, q) > before + rounding(before, scale)) continue;
            for (std::size_t n = i; n <= j; ++n) points[n] = v;
            moves += v != u ? 1 : 0;
            cornered = true;
          }
        }
      }
      if (cornered) {
        i = j + 1;
        continue;
      }
      // The circle of the run's disks D_{i-1}..D_j whose boundary passes nearest to u.
      std::size_t k = i - 1;
      for (std::size_t m = i - 1; m <= j; ++m) {
        const core::Disk& d = problem.disks[m];
        const core::Disk& best = problem.disks[k];
        if (std::abs((u - d.center).norm() - d.radius) < std::abs((u - best.center).norm() - best.radius)) k = m;
      }
      const core::Disk& circle = problem.disks[k];
      auto at = [&](double t) { return Vec2(circle.center + circle.radius * Vec2(std::cos(t), std::sin(t))); };
      // The minimiser is where the derivative of the length along the circle changes sign:
      // bisection on that sign (accurate to rounding, unlike a search on the length itself).
      auto slope = [&](double t) {
        const Vec2 w = at(t);
        const Vec2 tangent(-std::sin(t), std::cos(t));
        return ((w - p).normalized() + (w - q).normalized()).dot(tangent);
      };
      const Vec2 r = u - circle.center;
      const double t0 = std::atan2(r.y(), r.x());
      double lo = t0 - 1e-5;
      double hi = t0 + 1e-5;
      if (!(slope(lo) < 0.0 && slope(hi) > 0.0)) {
        i = j + 1;
        continue;
      }
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (slope(mid) < 0.0 ? lo : hi) = mid;
      }
      const Vec2 v = at(0.5 * (lo + hi));
      const bool ok = local_length(p, v, q) <= before + rounding(before, scale) && in_run(v);
      if (ok && v != u) {
        for (std::size_t n = i; n <= j; ++n) points[n] = v;
        ++moves;
      }
    }
    i = j + 1;
  }
  return moves;
}

}  // namespace

int snap_handovers(const SequenceProblem& problem, std::vector<Vec2>& points, int max_sweeps) {
  if (points.size() != problem.disks.size() + 1 || points.size() < 3) return 0;
  double scale = 0.0;
  for (const core::Disk& d : problem.disks) scale = std::max(scale, d.radius);
  const double vanish = 1e-9 * scale;
  std::vector<char> anchor(points.size(), 0);
  anchor.front() = 1;
  anchor.back() = 1;
  int moves = snap_corners(problem, points, 1e-6 * scale, scale, anchor);
  moves += refine_touches(problem, points, vanish, scale);
  moves += straighten(problem, points, vanish, scale, anchor);

  // Block-minimiser sweeps for whatever is left, then the touches and stretches once more
  // (a touch moves with its neighbours).
  const double still = 1e-12 * scale;
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    double largest_move = 0.0;
    for (std::size_t n = 1; n + 1 < points.size(); ++n) {
      const Vec2& p = points[n - 1];
      const Vec2& q = points[n + 1];
      const std::optional<Vec2> target = block_minimiser(lens_of(problem, n), p, q, points[n]);
      if (!target || *target == points[n]) continue;
      const double before = local_length(p, points[n], q);
      if (local_length(p, *target, q) > before + rounding(before, scale)) continue;
      largest_move = std::max(largest_move, (*target - points[n]).norm());
      points[n] = *target;
      ++moves;
    }
    if (largest_move <= still) break;
  }
  moves += refine_touches(problem, points, vanish, scale);
  moves += straighten(problem, points, vanish, scale, anchor);
  return moves;
}

}  // namespace cellfly::verify
