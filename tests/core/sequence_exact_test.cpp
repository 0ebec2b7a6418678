#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/geometry/tolerance.hpp"

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/sequence_exact/barrier_solver.hpp"
#include "cellfly/core/sequence_exact/bend_point_graph.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "cellfly/geometry/lens.hpp"
#include "core/support/random_sequences.hpp"
#include "core/support/seeded_property.hpp"

namespace cellfly::core::sequence_exact {
namespace {

void expect_feasible(const SequenceProblem& p, const std::vector<Vec2>& u) {
  ASSERT_EQ(u.size(), p.disks.size() + 1);
  EXPECT_EQ(u.front(), p.start);
  EXPECT_EQ(u.back(), p.goal);
  for (std::size_t n = 1; n < p.disks.size(); ++n) {
    EXPECT_TRUE((geometry::Lens{p.disks[n - 1], p.disks[n]}.contains(u[n]))) << "u_" << n;
  }
}

// The hand-computed cases of alternating_iteration_test.cpp.
TEST(SequenceExact, TwoDisksStraight) {
  const SequenceProblem p{{-0.5, 0.0}, {2.0, 0.0}, {{{0.0, 0.0}, 1.0}, {{1.5, 0.0}, 1.0}}};
  const SequenceOptimum r = solve_sequence_exactly(p);
  EXPECT_NEAR(r.length, 2.5, 1e-12);
  EXPECT_TRUE(r.certified);
  EXPECT_EQ(r.solver, SequenceSolver::BendPointGraph);
  expect_feasible(p, r.points);
}

TEST(SequenceExact, TwoDisksTurningAtCorner) {
  const SequenceProblem p{{0.0, -0.9}, {1.6, -0.9}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}}};
  const SequenceOptimum r = solve_sequence_exactly(p);
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(0.73), 1e-12);
  EXPECT_NEAR(r.points[1].x(), 0.8, 1e-12);
  EXPECT_NEAR(r.points[1].y(), -0.6, 1e-12);
  EXPECT_TRUE(r.certified);
}

TEST(SequenceExact, LChainTurnsAtLensCorners) {
  const SequenceProblem p{{-0.9, 0.0}, {1.6, 2.5}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}, {{1.6, 1.6}, 1.0}}};
  const SequenceOptimum r = solve_sequence_exactly(p);
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(3.25) + std::sqrt(0.08), 1e-12);
  EXPECT_NEAR(r.points[1].x(), 0.8, 1e-12);
  EXPECT_NEAR(r.points[1].y(), 0.6, 1e-12);
  EXPECT_NEAR(r.points[2].x(), 1.0, 1e-12);
  EXPECT_NEAR(r.points[2].y(), 0.8, 1e-12);
  EXPECT_TRUE(r.certified);
}

// Tangent disks: the single lens point (1, 0) is forced.
TEST(SequenceExact, TangentLensIsASinglePoint) {
  const SequenceProblem p{{-0.5, 0.3}, {2.5, -0.3}, {{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}}};
  const SequenceOptimum r = solve_sequence_exactly(p);
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(2.34), 1e-9);
  EXPECT_NEAR(r.points[1].x(), 1.0, 1e-8);
  EXPECT_TRUE(r.certified);
}

// A corner shared by two lenses: unit disks at (0,0) and (1.6,0) meet at c = (0.8,-0.6), and
// the disk (0.8,0.4) r=1 has c as its lowest point. For the sequence (1,2,3) from (0,-0.9) to
// (1.6,-0.9) nothing lower than c is covered, so u_1 = u_2 = c (a zero-length leg in disk 2).
TEST(SequenceExact, CornerSharedByTwoLenses) {
  const SequenceProblem p{{0.0, -0.9}, {1.6, -0.9}, {{{0.0, 0.0}, 1.0}, {{0.8, 0.4}, 1.0}, {{1.6, 0.0}, 1.0}}};
  const SequenceOptimum r = solve_sequence_exactly(p);
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(0.73), 1e-12);
  EXPECT_NEAR((r.points[1] - r.points[2]).norm(), 0.0, 1e-9);
  EXPECT_NEAR(r.points[1].y(), -0.6, 1e-9);
  EXPECT_TRUE(r.certified);
  EXPECT_EQ(r.solver, SequenceSolver::BendPointGraph);
}

// A touch on one circle: the small disk D2 (0.5,0.5) r=0.1 lies inside D1 (0,0) r=1 and
// D3 (1,0) r=1. The sequence (1,2,3) from (-0.5,0) to (1.5,0) must visit D2; by symmetry the
// best point is its lowest one (0.5,0.4), where the ellipse with foci s, t is tangent to the
// circle: u_1 = u_2 = (0.5,0.4), length 2 sqrt(1 + 0.16). No point on two circles is in D2,
// so the bend-point graph has no path and the barrier method answers.
TEST(SequenceExact, TouchOnASingleCircle) {
  const SequenceProblem p{{-0.5, 0.0}, {1.5, 0.0}, {{{0.0, 0.0}, 1.0}, {{0.5, 0.5}, 0.1}, {{1.0, 0.0}, 1.0}}};
  EXPECT_FALSE(shortest_bend_point_path(p).found);
  const SequenceOptimum r = solve_sequence_exactly(p);
  EXPECT_EQ(r.solver, SequenceSolver::Barrier);
  EXPECT_TRUE(r.certified);
  EXPECT_NEAR(r.length, 2.0 * std::sqrt(1.16), 1e-8);
  EXPECT_NEAR(r.points[1].x(), 0.5, 1e-4);
  EXPECT_NEAR(r.points[1].y(), 0.4, 1e-4);
  expect_feasible(p, r.points);
}

TEST(SequenceExact, SingleDiskAndInfeasibleInput) {
  const SequenceProblem one{{0.1, 0.0}, {0.5, 0.3}, {{{0.0, 0.0}, 1.0}}};
  EXPECT_NEAR(solve_sequence_exactly(one).length, 0.5, 1e-12);
  const SequenceProblem outside{{2.0, 0.0}, {0.5, 0.3}, {{{0.0, 0.0}, 1.0}}};
  EXPECT_THROW(solve_sequence_exactly(outside), std::invalid_argument);
  const SequenceProblem apart{{0.0, 0.0}, {3.0, 0.0}, {{{0.0, 0.0}, 1.0}, {{3.0, 0.0}, 1.0}}};
  EXPECT_THROW(solve_sequence_exactly(apart), std::invalid_argument);
}

// The barrier method alone reaches the hand-computed optima too.
TEST(SequenceExact, BarrierAloneMatchesHandCases) {
  const SequenceProblem chain{{-0.9, 0.0}, {1.6, 2.5}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}, {{1.6, 1.6}, 1.0}}};
  const BarrierResult r = solve_by_barrier(chain);
  const double expected = 2.0 * std::sqrt(3.25) + std::sqrt(0.08);
  EXPECT_NEAR(r.length, expected, 1e-9);
  EXPECT_LE(r.lower_bound, expected + 1e-12);
  EXPECT_GE(r.lower_bound, expected - 1e-9);
}

struct RandomCase {
  Scenario scenario;
  std::vector<int> sequence;
};

std::optional<RandomCase> random_case(std::uint64_t seed, std::size_t stations, bool unequal) {
  LayoutOptions o;
  o.layout = seed % 2 ? Layout::Uniform : Layout::Hex;
  o.stations = stations;
  Scenario sc = generate_instance(o, seed);
  if (unequal) {
    Rng rng(seed ^ 0x5eed);
    for (Station& s : sc.stations) s.radius *= rng.uniform(0.6, 1.4);
  }
  const AssociationGraph g(sc);
  Rng rng(seed);
  auto seq = testing::random_sequence(g, rng);
  if (!seq) return std::nullopt;
  return RandomCase{sc, *seq};
}

// On random sequences: feasible, certified, never longer than the paper's iteration, never
// shorter than the optimum over the whole coverage (visibility).
TEST(SequenceExact, RandomSequencesBetweenPaperAndGlobalOptimum) {
  testing::check_seeded(
      [] {
        const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000'000);
        const auto stations = *rc::gen::inRange<std::size_t>(5, 25);
        const bool unequal = *rc::gen::arbitrary<bool>();
        const auto c = random_case(seed, stations, unequal);
        RC_PRE(c.has_value());
        const SequenceProblem p = make_sequence_problem(c->scenario, c->sequence);
        const SequenceOptimum exact = solve_sequence_exactly(p);
        RC_ASSERT(exact.length - exact.lower_bound <= 1e-8 * exact.length);
        RC_ASSERT(std::abs(exact.length - polyline_length(exact.points)) <= 1e-9 * exact.length + 1e-12);
        for (std::size_t n = 1; n < p.disks.size(); ++n)
          RC_ASSERT((geometry::Lens{p.disks[n - 1], p.disks[n]}.contains(exact.points[n])));
        // Points within tolerance of a disk count as inside it, so other methods may be
        // shorter by up to twice the tolerance per handover point.
        const double slack = 2.0 * static_cast<double>(p.disks.size()) * geometry::slack(700.0) + 1e-9 * exact.length;
        const double paper = paper::alternate_handovers(p).length;
        RC_ASSERT(exact.length <= paper + slack);
        visibility::VisibilityPlanner vis;
        const PlanResult global = vis.plan(c->scenario);
        RC_ASSERT(global.feasible());
        RC_ASSERT(exact.length >= global.length - slack);
        RC_CLASSIFY(exact.solver == SequenceSolver::Barrier, "barrier needed");
        RC_CLASSIFY(exact.length < paper * (1.0 - 1e-6), "paper iteration stops short");
      },
      20240611, 300);
}

}  // namespace
}  // namespace cellfly::core::sequence_exact
