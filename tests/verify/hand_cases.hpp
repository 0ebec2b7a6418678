#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::verify::testing {

using core::Disk;
using core::SequenceProblem;
using core::Vec2;

/// A sequence whose optimum was worked out by hand (the derivation is in each comment).
struct HandCase {
  std::string name;
  SequenceProblem problem;
  double length = 0.0;             ///< the optimum of P3(B)
  std::vector<Vec2> handovers;     ///< the optimal u_1..u_{N-1} when unique (else empty)
  std::vector<Vec2> optimal_path;  ///< one optimal u_0..u_N; every optimum runs along this polyline
};

inline std::vector<HandCase> hand_cases() {
  std::vector<HandCase> cases;
  // Unit disks at (0,0) and (1.5,0); the segment (-0.5,0) -> (2,0) lies in their union: the
  // straight line, 2.5. Any handover on the segment inside the lens (x in [0.5, 1]) is optimal.
  cases.push_back({"two-disks-straight",
                   {{-0.5, 0.0}, {2.0, 0.0}, {{{0.0, 0.0}, 1.0}, {{1.5, 0.0}, 1.0}}},
                   2.5,
                   {},
                   {{-0.5, 0.0}, {0.75, 0.0}, {2.0, 0.0}}});
  // Unit disks at (0,0) and (1.6,0), start (0,-0.9), goal (1.6,-0.9) below the waist: the
  // segment leaves the union, so the path turns at the lower corner (0.8, -0.6)
  // (x = d/2, h = sqrt(1 - 0.64)): 2 sqrt(0.8^2 + 0.3^2).
  cases.push_back({"two-disks-corner",
                   {{0.0, -0.9}, {1.6, -0.9}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}}},
                   2.0 * std::sqrt(0.73),
                   {{0.8, -0.6}},
                   {{0.0, -0.9}, {0.8, -0.6}, {1.6, -0.9}}});
  // L-chain of unit disks (0,0), (1.6,0), (1.6,1.6); start (-0.9,0), goal (1.6,2.5). Corners
  // c12 = (0.8, 0.6), c23 = (1.0, 0.8); at both the bend e_prev + e_next is a non-negative
  // combination of the two outward normals, so s -> c12 -> c23 -> t is the (convex) optimum:
  // 2 sqrt(1.7^2 + 0.6^2) + sqrt(0.2^2 + 0.2^2). (Same case as tests/core/alternating_iteration_test.)
  cases.push_back({"l-chain-corners",
                   {{-0.9, 0.0}, {1.6, 2.5}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}, {{1.6, 1.6}, 1.0}}},
                   2.0 * std::sqrt(3.25) + std::sqrt(0.08),
                   {{0.8, 0.6}, {1.0, 0.8}},
                   {{-0.9, 0.0}, {0.8, 0.6}, {1.0, 0.8}, {1.6, 2.5}}});
  // Externally tangent unit disks at (0,0) and (2,0): the lens is the single point (1,0).
  // Start (-0.5,0.5), goal (2.5,0.5): 2 sqrt(1.5^2 + 0.5^2).
  cases.push_back({"tangent-disks",
                   {{-0.5, 0.5}, {2.5, 0.5}, {{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}}},
                   2.0 * std::sqrt(2.5),
                   {{1.0, 0.0}},
                   {{-0.5, 0.5}, {1.0, 0.0}, {2.5, 0.5}}});
  // D1 (-1,0) r 1.2, D2 (0,1.5) r 1, D3 (1,0) r 1.2; start (-2,0), goal (2,0). Any path of
  // the sequence has u_1 in D2, and |s - u_1| + |u_1 - u_2| + |u_2 - t| >= |s - u_1| + |u_1 - t|
  // >= min over D2 of |s - p| + |p - t|, which by symmetry is at D2's lowest point p = (0, 0.5);
  // p lies in D1 and D3 (|p - (+-1, 0)| = sqrt(1.25) < 1.2), so u_1 = u_2 = p attains it:
  // 2 sqrt(4.25), with a zero-length leg u_1 -> u_2. (Not unique: u_1 may also slide towards
  // the start along s -> p, or u_2 towards the goal along p -> t.)
  cases.push_back({"three-disks-zero-leg",
                   {{-2.0, 0.0}, {2.0, 0.0}, {{{-1.0, 0.0}, 1.2}, {{0.0, 1.5}, 1.0}, {{1.0, 0.0}, 1.2}}},
                   2.0 * std::sqrt(4.25),
                   {},
                   {{-2.0, 0.0}, {0.0, 0.5}, {0.0, 0.5}, {2.0, 0.0}}});
  // As above with D3' (0,1.6) r 1.05 inserted after D2: u_2 lies in D2 ∩ D3', whose lowest
  // point is D3''s bottom (0, 0.55) (inside D2: distance 0.95 to its centre); by the same
  // argument and symmetry the optimum is u_1 = u_2 = u_3 = (0, 0.55), two zero-length legs:
  // 2 sqrt(4 + 0.55^2) (the point lies in D1 and D4: sqrt(1 + 0.3025) < 1.2). Only u_2 is
  // unique; u_1 and u_3 may slide along the two segments.
  cases.push_back(
      {"four-disks-two-zero-legs",
       {{-2.0, 0.0}, {2.0, 0.0}, {{{-1.0, 0.0}, 1.2}, {{0.0, 1.5}, 1.0}, {{0.0, 1.6}, 1.05}, {{1.0, 0.0}, 1.2}}},
       2.0 * std::sqrt(4.3025),
       {},
       {{-2.0, 0.0}, {0.0, 0.55}, {0.0, 0.55}, {0.0, 0.55}, {2.0, 0.0}}});
  // Unit disks at (0,0) and (1,0); the start (0.5,0) lies in the lens and the goal (1.5,0) in
  // the second disk: the straight segment, 1, which u_1 = start attains (a zero-length first leg).
  cases.push_back({"start-in-lens",
                   {{0.5, 0.0}, {1.5, 0.0}, {{{0.0, 0.0}, 1.0}, {{1.0, 0.0}, 1.0}}},
                   1.0,
                   {},
                   {{0.5, 0.0}, {0.5, 0.0}, {1.5, 0.0}}});
  return cases;
}

/// Distance from p to the polyline `path`.
inline double distance_to_polyline(const Vec2& p, const std::vector<Vec2>& path) {
  double best = (p - path.front()).norm();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 d = path[i] - path[i - 1];
    const double len2 = d.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - path[i - 1]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (path[i - 1] + s * d - p).norm());
  }
  return best;
}

/// A hand case scaled and moved far from the origin (kilometre radii, UTM-like coordinates),
/// to exercise the solvers' scaling: lengths scale by `factor`.
inline HandCase scaled(const HandCase& c, double factor, const Vec2& offset) {
  HandCase out = c;
  out.name += "-scaled";
  auto move = [&](const Vec2& p) { return Vec2(offset + factor * p); };
  out.problem.start = move(c.problem.start);
  out.problem.goal = move(c.problem.goal);
  for (Disk& d : out.problem.disks) {
    d.center = move(d.center);
    d.radius *= factor;
  }
  out.length *= factor;
  for (Vec2& p : out.handovers) p = move(p);
  for (Vec2& p : out.optimal_path) p = move(p);
  return out;
}

}  // namespace cellfly::verify::testing
