#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::testing {

/// Checks a global path against its definition, with brute force over all disks: it runs from
/// s to t; every leg stays in the disk of its station, and that station has the least power
/// (nearest GBS for equal radii) at both ends and the middle of the leg; each handover point
/// has equal power to the two stations; the length is the polyline's.
inline void expect_valid_global_path(const std::vector<geometry::Disk>& disks, const geometry::Vec2& s,
                                     const geometry::Vec2& t, const core::PlanResult& r) {
  using geometry::Vec2;
  ASSERT_TRUE(r.feasible());
  ASSERT_EQ(r.waypoints.size(), r.sequence.size() + 1);
  EXPECT_EQ((r.waypoints.front() - s).norm(), 0.0);
  EXPECT_EQ((r.waypoints.back() - t).norm(), 0.0);
  double scale = 1.0;
  for (const geometry::Disk& d : disks) scale = std::max({scale, d.radius, d.center.norm()});
  const double tol = 1e-9 * scale;
  auto power = [&](int k, const Vec2& p) {
    const geometry::Disk& d = disks[static_cast<std::size_t>(k)];
    return (p - d.center).squaredNorm() - d.radius * d.radius;
  };
  for (std::size_t n = 0; n < r.sequence.size(); ++n) {
    const int b = r.sequence[n];
    const Vec2& u0 = r.waypoints[n];
    const Vec2& u1 = r.waypoints[n + 1];
    for (const Vec2& p : {u0, u1, Vec2(0.5 * (u0 + u1))}) {
      const geometry::Disk& d = disks[static_cast<std::size_t>(b)];
      EXPECT_LE((p - d.center).norm(), d.radius + tol) << "leg " << n << " leaves disk " << b;
      for (std::size_t k = 0; k < disks.size(); ++k) {
        EXPECT_LE(power(b, p), power(static_cast<int>(k), p) + tol * scale)
            << "leg " << n << " of station " << b << " is nearer station " << k;
      }
    }
  }
  for (const core::Handover& h : r.handovers) {
    EXPECT_NEAR(power(h.from, h.point), power(h.to, h.point), tol * scale);
  }
  EXPECT_NEAR(r.length, core::polyline_length(r.waypoints), tol);
}

}  // namespace cellfly::testing
