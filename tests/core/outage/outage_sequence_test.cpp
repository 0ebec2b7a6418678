// The per-sequence outage problem against hand-solved cases and an independent 1-D solve.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cellfly/core/outage/outage_bound.hpp"
#include "cellfly/core/outage/outage_solver.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"

namespace cellfly::core::outage {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

OutageSequenceProblem two_disks(Vec2 s, Vec2 t, Vec2 c2, double max_piece, double total = kInf) {
  OutageSequenceProblem p;
  p.start = s;
  p.goal = t;
  p.disks = {{{0.0, 0.0}, 1.0}, {c2, 1.0}};
  p.limits.max_piece = max_piece;
  p.limits.total = total;
  return p;
}

// For two unit disks mirrored by x -> m - x and a mirrored start and goal (s = (sx, sy),
// t = (2m - sx, sy)), the problem is convex and symmetric: the average of an optimum and its
// mirror image is an optimum, so some optimum has v = mirror(u). With u = (a, h) that leaves
// 2 |s - u| + |m - 2a| over u in the first disk with |m - 2a| <= D; for fixed a the best h
// is sy clamped to the disk. The 1-D minimum over a by dense sampling and golden section.
double mirrored_optimum(double sx, double sy, double m, double max_piece) {
  auto f = [&](double a) {
    const double reach = std::sqrt(std::max(0.0, 1.0 - a * a));
    const double h = std::clamp(sy, -reach, reach);
    return 2.0 * std::hypot(a - sx, h - sy) + std::abs(m - 2.0 * a);
  };
  const double lo = std::max(-1.0, 0.5 * (m - max_piece));
  const double hi = std::min(1.0, 0.5 * (m + max_piece));
  const int samples = 200000;
  double best_a = lo;
  double best = f(lo);
  for (int i = 1; i <= samples; ++i) {
    const double a = lo + (hi - lo) * i / samples;
    if (f(a) < best) {
      best = f(a);
      best_a = a;
    }
  }
  double l = std::max(lo, best_a - (hi - lo) / samples);
  double r = std::min(hi, best_a + (hi - lo) / samples);
  for (int it = 0; it < 200; ++it) {
    const double m1 = l + (r - l) / 3.0;
    const double m2 = r - (r - l) / 3.0;
    (f(m1) < f(m2) ? r : l) = f(m1) < f(m2) ? m2 : m1;
  }
  return std::min(best, f(0.5 * (l + r)));
}

void expect_feasible(const OutageSequenceProblem& p, const OutageOptimum& r) {
  ASSERT_EQ(r.points.size(), 2 * p.disks.size());
  EXPECT_EQ(r.points.front(), p.start);
  EXPECT_EQ(r.points.back(), p.goal);
  double total = 0.0;
  for (std::size_t i = 1; i + 1 < r.points.size(); ++i) {
    EXPECT_TRUE(p.disks[i / 2].contains(r.points[i])) << "point " << i;
  }
  for (std::size_t k = 1; k < p.disks.size(); ++k) {
    const double leg = (r.points[2 * k] - r.points[2 * k - 1]).norm();
    EXPECT_LE(leg, p.limits.max_piece * (1.0 + 1e-12)) << "outage leg " << k;
    total += leg;
  }
  EXPECT_LE(total, p.limits.total * (1.0 + 1e-12));
}

void expect_certified(const OutageOptimum& r) {
  EXPECT_TRUE(r.certified) << "length " << r.length << " bound " << r.lower_bound;
  EXPECT_LE(r.lower_bound, r.length);
  EXPECT_GE(r.lower_bound, r.length * (1.0 - 1e-9));
}

// Two unit disks 3 apart (gap 1), start and goal on the centre line: the straight line
// crosses the gap when the limit allows it.
TEST(OutageSequence, BridgeOnTheCentreLine) {
  const OutageSequenceProblem p = two_disks({-0.5, 0.0}, {3.5, 0.0}, {3.0, 0.0}, 1.2);
  const OutageOptimum r = solve_outage_sequence(p);
  EXPECT_NEAR(r.length, 4.0, 4e-9);
  expect_certified(r);
  expect_feasible(p, r);
  EXPECT_TRUE(outage_sequence_feasible(p));
  EXPECT_FALSE(outage_sequence_feasible(two_disks({-0.5, 0.0}, {3.5, 0.0}, {3.0, 0.0}, 0.9)));
  EXPECT_THROW((void)solve_outage_sequence(two_disks({-0.5, 0.0}, {3.5, 0.0}, {3.0, 0.0}, 0.9)), std::invalid_argument);
}

// Start and goal above the centre line: the straight line's gap is 3 - 2 sqrt(0.75) = 1.268;
// below that the bridge bends down to a shorter crossing.
TEST(OutageSequence, BridgeBelowAndAboveTheStraightGap) {
  for (double d : {1.05, 1.2, 1.26, 1.3, 2.0}) {
    const OutageSequenceProblem p = two_disks({0.0, 0.5}, {3.0, 0.5}, {3.0, 0.0}, d);
    const OutageOptimum r = solve_outage_sequence(p);
    const double expected = d >= 3.0 - 2.0 * std::sqrt(0.75) ? 3.0 : mirrored_optimum(0.0, 0.5, 3.0, d);
    EXPECT_NEAR(r.length, expected, 1e-9 * expected) << "D = " << d;
    expect_certified(r);
    expect_feasible(p, r);
  }
}

// Two overlapping unit disks (centres 1.6 apart): the straight line at height 0.95 leaves the
// union for 1.6 - 2 sqrt(1 - 0.95^2) = 0.9755; with less the path cuts across the notch above
// the lens's top corner (0.8, 0.6), with zero it turns at that corner.
TEST(OutageSequence, NotchCutAcross) {
  const double straight_gap = 1.6 - 2.0 * std::sqrt(1.0 - 0.95 * 0.95);
  for (double d : {0.0, 0.1, 0.4, 0.8, 0.97, 1.0, 3.0}) {
    const OutageSequenceProblem p = two_disks({-0.2, 0.95}, {1.8, 0.95}, {1.6, 0.0}, d);
    const OutageOptimum r = solve_outage_sequence(p);
    const double expected = d == 0.0            ? 2.0 * std::hypot(1.0, 0.35)
                            : d >= straight_gap ? 2.0
                                                : mirrored_optimum(-0.2, 0.95, 1.6, d);
    EXPECT_NEAR(r.length, expected, 1e-9 * expected) << "D = " << d;
    expect_certified(r);
    expect_feasible(p, r);
  }
  // Cutting the notch is shorter than the corner for any positive limit.
  const OutageOptimum small = solve_outage_sequence(two_disks({-0.2, 0.95}, {1.8, 0.95}, {1.6, 0.0}, 0.1));
  EXPECT_LT(small.length, 2.0 * std::hypot(1.0, 0.35) - 1e-3);
}

// The total limit over two gaps of 1: both crossings fit in 2.5, not in 1.5.
TEST(OutageSequence, TotalLimitOverTwoGaps) {
  OutageSequenceProblem p;
  p.start = {0.0, 0.0};
  p.goal = {6.0, 0.0};
  p.disks = {{{0.0, 0.0}, 1.0}, {{3.0, 0.0}, 1.0}, {{6.0, 0.0}, 1.0}};
  p.limits.total = 2.5;
  const OutageOptimum r = solve_outage_sequence(p);
  EXPECT_NEAR(r.length, 6.0, 6e-9);
  expect_certified(r);
  expect_feasible(p, r);
  p.limits.total = 1.5;
  EXPECT_FALSE(outage_sequence_feasible(p));
  p.limits.total = 2.5;
  p.limits.max_piece = 0.9;
  EXPECT_FALSE(outage_sequence_feasible(p));
}

// With the total limit binding, the start and goal above the line: the answer lies between
// the straight-line length and the length with each crossing limited to half the total
// (a feasible path for the total limit), and within it the solver's own bound.
TEST(OutageSequence, TotalLimitBindsBetweenKnownBounds) {
  OutageSequenceProblem p;
  p.start = {0.0, 0.7};
  p.goal = {6.0, 0.7};
  p.disks = {{{0.0, 0.0}, 1.0}, {{3.0, 0.0}, 1.0}, {{6.0, 0.0}, 1.0}};
  p.limits.total = 2.4;
  const OutageOptimum total = solve_outage_sequence(p);
  expect_certified(total);
  expect_feasible(p, total);
  OutageSequenceProblem halves = p;
  halves.limits = {1.2, kInf};
  const OutageOptimum each = solve_outage_sequence(halves);
  expect_certified(each);
  // By symmetry the total limit's optimum splits it evenly, so both are the same problem.
  EXPECT_NEAR(total.length, each.length, 1e-9 * each.length);
  EXPECT_GT(total.length, 6.0 + 1e-3);
}

// Zero tolerance is P3(B): the same optimum as sequence_exact.
TEST(OutageSequence, ZeroToleranceIsTheCoverageProblem) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int trial = 0; trial < 20; ++trial) {
    OutageSequenceProblem p;
    // Consecutive centres at most 1.97 apart: the lenses are not empty.
    p.disks = {{{0.0, 0.0}, 1.0}, {{1.5 + u(rng), u(rng)}, 1.0}, {{2.8 + u(rng), 0.6 + u(rng)}, 1.0}};
    p.start = p.disks[0].center + Vec2(u(rng), u(rng));
    p.goal = p.disks[2].center + Vec2(u(rng), u(rng));
    p.limits.max_piece = 0.0;
    const OutageOptimum r = solve_outage_sequence(p);
    const sequence_exact::SequenceOptimum e =
        sequence_exact::solve_sequence_exactly(SequenceProblem{p.start, p.goal, p.disks});
    EXPECT_NEAR(r.length, e.length, 1e-12 * e.length);
    // A tiny positive limit, by the barrier, approaches it from below.
    p.limits.max_piece = 1e-9;
    const OutageOptimum tiny = solve_outage_sequence(p);
    expect_certified(tiny);
    EXPECT_LE(tiny.length, e.length * (1.0 + 1e-9));
    EXPECT_GE(tiny.length, e.length - 1e-6);
  }
}

// Random chains with random limits: certified, feasible, and monotone in the limit.
TEST(OutageSequence, RandomChainsCertifiedAndMonotone) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int trial = 0; trial < 30; ++trial) {
    OutageSequenceProblem p;
    Vec2 c(0.0, 0.0);
    for (int k = 0; k < 5; ++k) {
      p.disks.push_back({c, 1.0 + 0.3 * u(rng)});
      c += Vec2(2.0 + 0.8 * u(rng), 1.5 * u(rng));
    }
    p.start = p.disks.front().center + Vec2(0.5 * u(rng), 0.5 * u(rng));
    p.goal = p.disks.back().center + Vec2(0.5 * u(rng), 0.5 * u(rng));
    double previous = kInf;
    for (double d : {0.8, 1.2, 2.0, 4.0}) {
      p.limits.max_piece = d;
      if (!outage_sequence_feasible(p)) continue;
      const OutageOptimum r = solve_outage_sequence(p);
      expect_certified(r);
      expect_feasible(p, r);
      EXPECT_LE(r.length, previous * (1.0 + 1e-9));
      previous = r.length;
    }
  }
}

// The bound holds for any y, also far from the optimum's: never above a feasible path.
TEST(OutageSequence, BoundBelowFeasiblePathsForRandomY) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const OutageSequenceProblem p = two_disks({0.0, 0.5}, {3.0, 0.5}, {3.0, 0.0}, 1.1, 1.1);
  const OutageOptimum r = solve_outage_sequence(p);
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<Vec2> y{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    EXPECT_LE(outage_lower_bound(p, y), r.length);
  }
}

}  // namespace
}  // namespace cellfly::core::outage
