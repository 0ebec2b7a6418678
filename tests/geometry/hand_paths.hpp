#pragma once

// Hand-solved paths shared by the certificate tests (the same cases as
// tests/core/alternating_iteration_test.cpp, plus tangent disks and a merged handover).

#include <cmath>
#include <vector>

#include "cellfly/geometry/disk.hpp"

namespace cellfly::geometry::testing {

struct HandPath {
  Vec2 start;
  Vec2 goal;
  std::vector<Disk> disks;
  std::vector<Vec2> points;  // u_0..u_N
};

// Unit disks at (0,0) and (1.5,0); the straight segment (-0.5,0) -> (2,0) is optimal, handing
// over where it leaves disk a, at (1,0).
inline HandPath two_disks_straight() {
  return {{-0.5, 0.0}, {2.0, 0.0}, {{{0.0, 0.0}, 1.0}, {{1.5, 0.0}, 1.0}}, {{-0.5, 0.0}, {1.0, 0.0}, {2.0, 0.0}}};
}

// Unit disks at (0,0) and (1.6,0), start (0,-0.9), goal (1.6,-0.9): the optimum turns at the
// lower lens corner (0.8, -0.6) (x = d/2, h = sqrt(1 - 0.64)).
inline HandPath two_disks_turning() {
  return {{0.0, -0.9}, {1.6, -0.9}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}}, {{0.0, -0.9}, {0.8, -0.6}, {1.6, -0.9}}};
}

// L-chain of unit disks (0,0), (1.6,0), (1.6,1.6); start (-0.9,0), goal (1.6,2.5): turns at the
// lens corners (0.8,0.6) and (1.0,0.8).
inline HandPath l_chain() {
  return {{-0.9, 0.0},
          {1.6, 2.5},
          {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}, {{1.6, 1.6}, 1.0}},
          {{-0.9, 0.0}, {0.8, 0.6}, {1.0, 0.8}, {1.6, 2.5}}};
}

// Unit disks touching at (1,0) (d = 2 exactly): the region is that point, the path bends there.
inline HandPath tangent_pair() {
  return {{-0.5, 0.5}, {2.5, 0.5}, {{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}}, {{-0.5, 0.5}, {1.0, 0.0}, {2.5, 0.5}}};
}

// Three disks with a zero-length leg: D1 (0,0) r1, D2 (1.6,0) r1, D3 (1.0,1.2) r1. The path
// s = (-0.9,0) -> w -> w -> t = (1.2,1.6) with w = (0.8,0.6), the upper corner of D1 ∩ D2, which
// lies inside D3 (|w - g3| = sqrt(0.4)), so u_1 = u_2 = w. KKT by hand: e_prev = (-1.7,-0.6)/|.|,
// e_next = (0.4,1)/|.|, e_prev + e_next = (-0.572, 0.595), between the outward normals (0.8,0.6)
// and (-0.8,0.6) of D1 and D2 at w (angles 36.9..143.1 degrees; it is at 133.9). With y_2 = y_3
// the multipliers of both lenses are valid, so by convexity this path is optimal.
inline HandPath three_disks_merged() {
  return {{-0.9, 0.0},
          {1.2, 1.6},
          {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}, {{1.0, 1.2}, 1.0}},
          {{-0.9, 0.0}, {0.8, 0.6}, {0.8, 0.6}, {1.2, 1.6}}};
}

}  // namespace cellfly::geometry::testing
