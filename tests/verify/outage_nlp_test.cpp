// The outage sequence problem in Ipopt and NLopt against hand-solved cases, an independent
// 1-D solve and the exact solver (core::outage::solve_outage_sequence).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/outage/outage_search.hpp"
#include "cellfly/core/outage/outage_solver.hpp"
#include "cellfly/verify/ipopt_sequence_solver.hpp"
#include "cellfly/verify/nlopt_sequence_solver.hpp"
#include "cellfly/verify/outage_nlp.hpp"

namespace cellfly::verify {
namespace {

using core::outage::OutageSequenceProblem;
constexpr double kInf = std::numeric_limits<double>::infinity();
// The agreement the coverage-only cross-check asks of Ipopt and NLopt (solver_agreement_property_test).
constexpr double kAgreement = 1e-7;

OutageSequenceProblem two_unit_disks(Vec2 s, Vec2 t, Vec2 c2, double max_piece, double total = kInf) {
  OutageSequenceProblem p;
  p.start = s;
  p.goal = t;
  p.disks = {{{0.0, 0.0}, 1.0}, {c2, 1.0}};
  p.limits.max_piece = max_piece;
  p.limits.total = total;
  return p;
}

// Two unit disks centred (0,0) and (m,0), start (sx, sy), goal (m - sx, sy): by the mirror
// symmetry some optimum has v = mirror(u), u = (a, h), leaving 2 |s - u| + |m - 2a| with
// |m - 2a| <= D; for fixed a the best h is sy clamped to the disk. Minimised over a by dense
// sampling, then golden section.
double mirrored_optimum(double sx, double sy, double m, double max_piece) {
  auto f = [&](double a) {
    const double reach = std::sqrt(std::max(0.0, 1.0 - a * a));
    const double h = std::clamp(sy, -reach, reach);
    return 2.0 * std::hypot(a - sx, h - sy) + std::abs(m - 2.0 * a);
  };
  const double lo = std::max(-1.0, 0.5 * (m - max_piece));
  const double hi = std::min(1.0, 0.5 * (m + max_piece));
  const int samples = 100000;
  double best_a = lo;
  for (int i = 1; i <= samples; ++i) {
    const double a = lo + (hi - lo) * i / samples;
    if (f(a) < f(best_a)) best_a = a;
  }
  double l = std::max(lo, best_a - (hi - lo) / samples);
  double r = std::min(hi, best_a + (hi - lo) / samples);
  for (int it = 0; it < 200; ++it) {
    const double m1 = l + (r - l) / 3.0;
    const double m2 = r - (r - l) / 3.0;
    if (f(m1) < f(m2)) {
      r = m2;
    } else {
      l = m1;
    }
  }
  return std::min(f(best_a), f(0.5 * (l + r)));
}

// Both NLP solvers succeed, return feasible x_0..x_M, and agree with `expected` to kAgreement.
void expect_both(const OutageSequenceProblem& p, double expected, const std::string& where) {
  const SequenceSolution ipopt = solve_outage_with_ipopt(p);
  const SequenceSolution nlopt = solve_outage_with_nlopt(p);
  for (const SequenceSolution* s : {&ipopt, &nlopt}) {
    EXPECT_TRUE(s->success) << where << ": " << s->solver << " " << s->status << " (" << s->formulation << ")";
    EXPECT_TRUE(check_outage_path(p, s->points).feasible) << where << ": " << s->solver;
    EXPECT_NEAR(s->length, core::polyline_length(s->points), 1e-12 * s->length) << where;
    EXPECT_LE(relative_difference(s->length, expected), kAgreement)
        << where << ": " << s->solver << " " << s->length << " expected " << expected << " (" << s->formulation << ")";
  }
}

// The straight line crosses the gap of 1 between disks 3 apart when the limit allows it.
TEST(OutageNlp, BridgeOnTheCentreLine) {
  expect_both(two_unit_disks({-0.5, 0.0}, {3.5, 0.0}, {3.0, 0.0}, 1.2), 4.0, "bridge D 1.2");
  expect_both(two_unit_disks({-0.5, 0.0}, {3.5, 0.0}, {3.0, 0.0}, kInf, 1.0 + 1e-6), 4.0, "bridge total 1 + 1e-6");
}

// D below the gap: no path exists; both solvers say so (not feasible, not a success).
TEST(OutageNlp, BridgeBelowTheGapIsInfeasible) {
  for (const OutageSequenceProblem& p : {two_unit_disks({-0.5, 0.0}, {3.5, 0.0}, {3.0, 0.0}, 0.9),
                                         two_unit_disks({-0.5, 0.0}, {3.5, 0.0}, {3.0, 0.0}, kInf, 0.9)}) {
    ASSERT_FALSE(core::outage::outage_sequence_feasible(p));
    for (const SequenceSolution& s : {solve_outage_with_ipopt(p), solve_outage_with_nlopt(p)}) {
      EXPECT_FALSE(s.success) << s.solver;
      EXPECT_FALSE(check_outage_path(p, s.points).feasible) << s.solver;
      EXPECT_GT(s.max_violation, 0.05) << s.solver;  // at least 0.1 too long in total
    }
  }
}

// Start and goal above the centre line: at D >= 3 - 2 sqrt(0.75) the straight line 3; below
// it the bridge bends down to a shorter crossing (the mirrored 1-D solve).
TEST(OutageNlp, BridgeBelowAndAboveTheStraightGap) {
  for (double d : {1.05, 1.2, 1.3, 2.0}) {
    const double expected = d >= 3.0 - 2.0 * std::sqrt(0.75) ? 3.0 : mirrored_optimum(0.0, 0.5, 3.0, d);
    expect_both(two_unit_disks({0.0, 0.5}, {3.0, 0.5}, {3.0, 0.0}, d), expected, "bridge D " + std::to_string(d));
  }
}

// Overlapping disks 1.6 apart, start and goal at height 0.95: the straight line 2 when its
// gap 1.6 - 2 sqrt(1 - 0.95^2) fits, a cut across the notch below that, the lens corner
// (0.8, 0.6) at zero tolerance.
TEST(OutageNlp, NotchCutAcross) {
  const double straight_gap = 1.6 - 2.0 * std::sqrt(1.0 - 0.95 * 0.95);
  for (double d : {0.0, 0.1, 0.4, 0.8, 1.0, 3.0}) {
    const double expected = d == 0.0            ? 2.0 * std::hypot(1.0, 0.35)
                            : d >= straight_gap ? 2.0
                                                : mirrored_optimum(-0.2, 0.95, 1.6, d);
    expect_both(two_unit_disks({-0.2, 0.95}, {1.8, 0.95}, {1.6, 0.0}, d), expected, "notch D " + std::to_string(d));
  }
}

// Three unit disks 3 apart: both crossings of 1 fit a total of 2.5 (the straight line 6);
// not 1.5.
TEST(OutageNlp, TotalLimitOverTwoGaps) {
  OutageSequenceProblem p;
  p.start = {0.0, 0.0};
  p.goal = {6.0, 0.0};
  p.disks = {{{0.0, 0.0}, 1.0}, {{3.0, 0.0}, 1.0}, {{6.0, 0.0}, 1.0}};
  p.limits.total = 2.5;
  expect_both(p, 6.0, "total 2.5");
  p.limits.total = 1.5;
  for (const SequenceSolution& s : {solve_outage_with_ipopt(p), solve_outage_with_nlopt(p)}) {
    EXPECT_FALSE(s.success) << s.solver;
  }
}

// Zero tolerance is P3(B): the coverage-only NLP's answer, with u_k = v_k.
TEST(OutageNlp, ZeroToleranceIsTheCoverageOnlyAnswer) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int trial = 0; trial < 8; ++trial) {
    OutageSequenceProblem p;
    p.disks = {{{0.0, 0.0}, 1.0}, {{1.5 + u(rng), u(rng)}, 1.0}, {{2.8 + u(rng), 0.6 + u(rng)}, 1.0}};
    p.start = p.disks[0].center + Vec2(u(rng), u(rng));
    p.goal = p.disks[2].center + Vec2(u(rng), u(rng));
    p.limits.max_piece = 0.0;
    const SequenceProblem p3{p.start, p.goal, p.disks};
    const SequenceSolution ipopt3 = solve_with_ipopt(p3);
    const SequenceSolution nlopt3 = solve_with_nlopt(p3);
    const SequenceSolution ipopt = solve_outage_with_ipopt(p);
    const SequenceSolution nlopt = solve_outage_with_nlopt(p);
    EXPECT_EQ(ipopt.length, ipopt3.length);
    EXPECT_EQ(nlopt.length, nlopt3.length);
    ASSERT_EQ(ipopt.points.size(), 6u);
    EXPECT_EQ(ipopt.points[1], ipopt.points[2]);
    EXPECT_EQ(ipopt.points[3], ipopt.points[4]);
    EXPECT_EQ(ipopt.points[1], ipopt3.points[1]);
    // and the exact outage solver's zero-tolerance answer
    const double exact = core::outage::solve_outage_sequence(p).length;
    EXPECT_LE(relative_difference(ipopt.length, exact), kAgreement);
    EXPECT_LE(relative_difference(nlopt.length, exact), kAgreement);
  }
}

// Random chains of five disks (gaps and overlaps) under random limits of either kind:
// Ipopt, NLopt and the exact solver agree to kAgreement.
TEST(OutageNlp, RandomChainsAgreeWithTheExactSolver) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int compared = 0;
  for (int trial = 0; trial < 24; ++trial) {
    OutageSequenceProblem p;
    Vec2 c(0.0, 0.0);
    for (int k = 0; k < 5; ++k) {
      p.disks.push_back({c, 1.0 + 0.3 * u(rng)});
      c += Vec2(2.0 + 0.8 * u(rng), 1.5 * u(rng));
    }
    p.start = p.disks.front().center + Vec2(0.5 * u(rng), 0.5 * u(rng));
    p.goal = p.disks.back().center + Vec2(0.5 * u(rng), 0.5 * u(rng));
    const bool total = trial % 3 == 2;
    for (double d : {0.8, 1.2, 2.0, 4.0}) {
      p.limits = total ? core::outage::OutageLengths{kInf, 2.0 * d} : core::outage::OutageLengths{d, kInf};
      if (trial % 3 == 1) p.limits.total = 3.0 * d;
      if (!core::outage::outage_sequence_feasible(p)) continue;
      const core::outage::OutageOptimum exact = core::outage::solve_outage_sequence(p);
      ASSERT_TRUE(exact.certified);
      expect_both(p, exact.length, "trial " + std::to_string(trial) + " D " + std::to_string(d));
      ++compared;
    }
  }
  EXPECT_GE(compared, 40);
}

// Seeded generated maps: the sequence the outage search chooses, solved by all three.
TEST(OutageNlp, SearchedSequencesOfGeneratedMapsAgree) {
  int compared = 0;
  for (std::uint64_t index = 0; index < 12; ++index) {
    core::LayoutOptions o;
    o.stations = 8 + index % 5;
    o.width = o.height = 2500.0;
    core::Scenario sc = core::generate_instance(o, core::instance_seed(20, index));
    sc.uav.speed = 30.0;
    core::outage::OutageSearchOptions options;
    options.limits = {30.0 * (2.0 + static_cast<double>(index % 4)), index % 2 ? 30.0 * 12.0 : kInf};
    const core::outage::OutageSearchResult found = core::outage::search_outage_sequences(sc, options);
    if (!found.found) continue;
    const OutageSequenceProblem p = core::outage::make_outage_problem(sc, found.sequence, options.limits);
    if (p.disks.size() < 2) continue;
    expect_both(p, found.best.length, "instance " + std::to_string(index));
    ++compared;
  }
  EXPECT_GE(compared, 6);
}

}  // namespace
}  // namespace cellfly::verify
