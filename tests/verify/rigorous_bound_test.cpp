#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/core/sequence_exact/dual_bound.hpp"
#include "cellfly/geometry/dual_bound.hpp"
#include "cellfly/verify/verifier.hpp"
#include "core/support/random_sequences.hpp"
#include "support/hp_dual_bound.hpp"
#include "support/seeded_property.hpp"

namespace cellfly::verify {
namespace {

namespace hp = cellfly::testing::hp;
using cellfly::testing::check_seeded;
using cellfly::testing::uniform_in;

// The 50-digit evaluation is itself off by about 1e-48 of the coordinates: a reported bound
// may exceed it by no more than that (far below one double ulp of anything reported).
hp::Real hp_slack(const SequenceProblem& p) {
  double scale = std::max(p.start.norm(), p.goal.norm());
  for (const core::Disk& d : p.disks) scale = std::max(scale, d.center.norm() + d.radius);
  return hp::Real(1e-40) * hp::Real(scale) * hp::Real(static_cast<double>(p.disks.size() + 1));
}

struct Instance {
  SequenceProblem problem;
  std::string where;
};

// A seeded random instance and a random feasible sequence of its association graph.
std::optional<Instance> random_instance(std::uint64_t index, std::size_t stations, std::size_t max_length) {
  core::LayoutOptions o;
  o.stations = stations;
  o.layout = index % 2 == 0 ? core::Layout::Uniform : core::Layout::Hex;
  const std::uint64_t seed = core::instance_seed(57, index);
  const core::Scenario sc = core::generate_instance(o, seed);
  const core::AssociationGraph graph(sc);
  core::Rng rng(seed);
  const auto sequence = cellfly::testing::random_sequence(graph, rng, max_length);
  if (!sequence) return std::nullopt;
  return Instance{core::make_sequence_problem(sc, *sequence),
                  "index " + std::to_string(index) + ", " + std::to_string(stations) + " stations, " +
                      std::to_string(sequence->size()) + " in the sequence"};
}

// Dual points of every kind a caller may pass: the leg directions of a path, the same with
// neighbours made almost equal (tiny c), and arbitrary vectors of norms up to 1.3 (rescaled).
std::vector<Vec2> random_dual(const SequenceProblem& p, const std::vector<Vec2>& path, int kind) {
  std::vector<Vec2> y = core::sequence_exact::leg_directions(p, path);
  if (kind == 1) {
    for (std::size_t n = 1; n < y.size(); ++n) {
      const double t = *uniform_in<int>(0, 3) == 0 ? 1e-15 : 0.0;
      y[n] = y[n - 1] + Vec2(t, -t);
    }
  } else if (kind == 2) {
    for (Vec2& v : y) {
      const double angle = *uniform_in<int>(0, 1 << 20) * (2.0 * M_PI / (1 << 20));
      const double r = *uniform_in<int>(0, 1301) / 1000.0;
      v = Vec2(r * std::cos(angle), r * std::sin(angle));
    }
  }
  return y;
}

// The one routine against the 50-digit evaluation, from the same dual points: never above it.
TEST(RigorousDualBound, NeverAboveTheHighPrecisionValueOnRandomDuals) {
  int checked = 0;
  int scaled = 0;
  check_seeded(
      [&] {
        const auto index = *uniform_in<std::uint64_t>(0, 1u << 30);
        const auto inst = random_instance(index, *uniform_in<std::size_t>(3, 25), 14);
        RC_PRE(inst.has_value());
        const SequenceProblem& p = inst->problem;
        const core::paper::AlternatingResult path = core::paper::alternate_handovers(p);
        const int kind = *uniform_in<int>(0, 3);
        const std::vector<Vec2> y = random_dual(p, path.points, kind);
        const double reported = geometry::dual_lower_bound(p.start, p.goal, p.disks, y);
        const hp::Real exact = hp::dual_bound(p.start, p.goal, p.disks, y);
        if (!(hp::Real(reported) <= exact + hp_slack(p))) {
          RC_FAIL(inst->where + ", kind " + std::to_string(kind) + ": reported " + std::to_string(reported) +
                  " above " + exact.str(25));
        }
        // And below the length of the (feasible) path itself: weak duality, exactly.
        if (hp::strictly_feasible(p.start, p.goal, p.disks, path.points)) {
          RC_ASSERT(hp::Real(reported) <= hp::length(path.points));
        }
        scaled += kind == 2 ? 1 : 0;
        ++checked;
      },
      20261219, 600);
  EXPECT_GT(checked, 500);
  EXPECT_GT(scaled, 100);
}

// Hand-made degenerate lenses (nested, internally and externally tangent, the same disk, a
// corner on the axis) in every direction c: the lens minimum never above the 50-digit one.
TEST(RigorousDualBound, LensMinimumOnDegenerateLenses) {
  const std::vector<std::pair<core::Disk, core::Disk>> lenses{
      {{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}},                   // external tangency: one point
      {{{0.0, 0.0}, 2.0}, {{1.0, 0.0}, 1.0}},                   // internal tangency
      {{{0.0, 0.0}, 3.0}, {{0.5, 0.25}, 1.0}},                  // nested
      {{{1.0, 1.0}, 1.0}, {{1.0, 1.0}, 1.0}},                   // the same disk
      {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}},                   // corners (0.8, +-0.6)
      {{{1e6, -3e6}, 700.0}, {{1e6 + 1399.999, -3e6}, 700.0}},  // a thin lens far from the origin
  };
  int checked = 0;
  for (const auto& [a, b] : lenses) {
    for (int k = 0; k < 720; ++k) {
      const double angle = k * (M_PI / 360.0);
      const Vec2 c(std::cos(angle) * 0.7, std::sin(angle) * 0.7);
      const double reported = geometry::lens_linear_minimum_lower(a, b, c);
      const hp::Real exact =
          hp::lens_minimum(hp::of(c), hp::of(a.center), hp::Real(a.radius), hp::of(b.center), hp::Real(b.radius));
      EXPECT_LE(hp::Real(reported), exact + hp::Real(1e-30)) << "lens " << checked / 720 << " angle " << angle;
      // Tight: within a few ulps of the coordinates.
      EXPECT_GE(hp::Real(reported), exact - hp::Real(1e-9) * hp::Real(1.0 + a.center.norm()));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6 * 720);
}

// The bracket of verify_sequence on random sequences: the 50-digit LB(dual) is never below the
// reported lower bound, lower <= upper, the upper bound is above the path's 50-digit length,
// and the lower bound is below the 50-digit length of every solver's path that lies exactly in
// its disks (so below the exact optimum).
TEST(RigorousBracket, VerifySequenceOnRandomSequences) {
  const std::vector<NamedSolver> solvers = default_solvers();
  int checked = 0;
  int compared_with_optima = 0;
  check_seeded(
      [&] {
        const auto index = *uniform_in<std::uint64_t>(0, 1u << 30);
        const auto inst = random_instance(index, *uniform_in<std::size_t>(3, 15), 9);
        RC_PRE(inst.has_value());
        const SequenceProblem& p = inst->problem;
        const core::paper::AlternatingResult path = core::paper::alternate_handovers(p);
        const SequenceVerification v = verify_sequence(p, {}, path, solvers, {});
        RC_ASSERT(v.dual.size() == p.disks.size());
        const hp::Real lb(v.lower_bound);
        if (!(lb <= hp::dual_bound(p.start, p.goal, p.disks, v.dual) + hp_slack(p))) {
          RC_FAIL(inst->where + ": lower bound above the 50-digit LB(dual)");
        }
        RC_ASSERT(v.lower_bound <= v.upper_bound);
        RC_ASSERT(hp::Real(v.upper_bound) >= hp::length(path.points));
        RC_ASSERT(v.certified_gap >= v.upper_bound - v.lower_bound);
        for (const SequenceSolution& s : v.solutions) {
          if (!hp::strictly_feasible(p.start, p.goal, p.disks, s.points)) continue;
          if (!(lb <= hp::length(s.points))) {
            RC_FAIL(inst->where + ": lower bound " + std::to_string(v.lower_bound) + " above " + s.solver +
                    "'s exact length " + hp::length(s.points).str(25));
          }
          ++compared_with_optima;
        }
        ++checked;
      },
      20261220, 40);
  EXPECT_GT(checked, 30);
  EXPECT_GT(compared_with_optima, checked / 2);
  ::testing::Test::RecordProperty("solver_paths_compared", compared_with_optima);
}

// The verdict comes from the bracket: an optimal path closes it, a wrong corner is proved
// suboptimal (a feasible shorter path), and a path off its lens is infeasible whatever its length.
TEST(RigorousBracket, VerdictsFollowTheBracketAndFeasibility) {
  // Radius 5 at (0,0), (8,0): the corners (4, +-3) are doubles.
  const SequenceProblem turn{{0.0, -4.5}, {8.0, -4.5}, {{{0.0, 0.0}, 5.0}, {{8.0, 0.0}, 5.0}}};
  auto path_of = [](std::vector<Vec2> points) {
    core::paper::AlternatingResult r;
    r.points = std::move(points);
    r.length = core::polyline_length(r.points);
    return r;
  };
  const auto solvers = default_solvers();
  const SequenceVerification optimal =
      verify_sequence(turn, {0, 1}, path_of({turn.start, {4.0, -3.0}, turn.goal}), solvers, {});
  EXPECT_EQ(optimal.verdict, SequenceVerdict::OptimalForSequence);
  EXPECT_LE(optimal.certified_gap, 1e-9 * optimal.upper_bound);
  const SequenceVerification wrong =
      verify_sequence(turn, {0, 1}, path_of({turn.start, {4.0, 3.0}, turn.goal}), solvers, {});
  EXPECT_EQ(wrong.verdict, SequenceVerdict::Suboptimal);
  const SequenceVerification outside =
      verify_sequence(turn, {0, 1}, path_of({turn.start, {4.0, -3.5}, turn.goal}), solvers, {});
  EXPECT_FALSE(outside.feasible);
  EXPECT_EQ(outside.verdict, SequenceVerdict::InfeasiblePath);
  // |(4, -3.5)| - 5 = sqrt(28.25) - 5 from both disks, bounded from above.
  EXPECT_GE(outside.max_violation_m, std::sqrt(28.25) - 5.0);
  EXPECT_LE(outside.max_violation_m, std::sqrt(28.25) - 5.0 + 1e-14);
}

// verify_plan verifies another method's own sequence and path; a plan not in association form
// is refused.
TEST(VerifyPlan, VerifiesMethodOnesOwnSequence) {
  core::LayoutOptions o;
  o.stations = 12;
  const core::Scenario sc = core::generate_instance(o, core::instance_seed(5, 3));
  const core::PlanResult plan = core::make_planner("method1")->plan(sc);
  ASSERT_TRUE(plan.feasible());
  const VerificationReport report = verify_plan(sc, plan);
  EXPECT_EQ(report.method, "method1");
  ASSERT_EQ(report.sequences.size(), 1u);
  EXPECT_EQ(report.sequences.front().sequence, plan.sequence);
  EXPECT_EQ(report.sequences.front().planner_points, plan.waypoints);
  EXPECT_LE(report.sequences.front().lower_bound, report.sequences.front().upper_bound);

  core::PlanResult broken = plan;
  broken.waypoints.pop_back();
  EXPECT_FALSE(verifiable(broken));
  EXPECT_THROW((void)verify_plan(sc, broken), std::invalid_argument);
}

// Over all sequences: the rigorous global lower bound (branch and bound's pruned prefix bounds
// and every evaluated sequence's lower bound) is at most the exact optimum of every sequence,
// taken from an exhaustive run (the 50-digit length of each solver path lying exactly in its
// disks), with and without the union-optimum floor; without the floor it proves the planner's
// answer optimal over all sequences on most instances.
TEST(GlobalLowerBound, BelowEverySequencesOptimum) {
  int checked = 0;
  int proved = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    core::LayoutOptions o;
    o.stations = 5;
    o.width = 1800.0;
    o.height = 1800.0;
    o.layout = seed % 2 ? core::Layout::Hex : core::Layout::Uniform;
    const core::Scenario sc = core::generate_instance(o, core::instance_seed(71, seed));
    core::paper::SequenceSearchOptions all;
    all.branch_and_bound = false;
    const VerificationReport exhaustive = verify_scenario(sc, all);
    if (!exhaustive.plan.feasible()) continue;
    hp::Real optimum = std::numeric_limits<double>::infinity();
    for (const SequenceVerification& v : exhaustive.sequences) {
      const SequenceProblem p = core::make_sequence_problem(sc, v.sequence);
      for (const SequenceSolution& s : v.solutions) {
        if (hp::strictly_feasible(p.start, p.goal, p.disks, s.points))
          optimum = std::min(optimum, hp::length(s.points));
      }
    }
    ASSERT_TRUE(std::isfinite(static_cast<double>(optimum))) << "seed " << seed;
    ASSERT_TRUE(std::isfinite(exhaustive.global_lower_bound));
    EXPECT_LE(hp::Real(exhaustive.global_lower_bound), optimum) << "seed " << seed;
    for (const bool floor : {false, true}) {
      core::paper::SequenceSearchOptions bb;
      bb.optimum_floor = floor;
      const VerificationReport report = verify_scenario(sc, bb);
      ASSERT_TRUE(std::isfinite(report.global_lower_bound)) << "seed " << seed;
      EXPECT_LE(hp::Real(report.global_lower_bound), optimum) << "seed " << seed << " floor " << floor;
      EXPECT_LE(report.global_lower_bound, report.sequences.front().upper_bound);
      if (!floor) proved += report.optimal_over_all_sequences ? 1 : 0;
    }
    ++checked;
  }
  EXPECT_GE(checked, 4);
  EXPECT_GE(proved * 2, checked);
  ::testing::Test::RecordProperty("instances", checked);
  ::testing::Test::RecordProperty("proved_optimal_over_all_sequences_without_floor", proved);
}

}  // namespace
}  // namespace cellfly::verify
