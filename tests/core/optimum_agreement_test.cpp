#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>

#include "cellfly/core/baselines/method1_planner.hpp"
#include "cellfly/core/baselines/method2_planner.hpp"
#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "cellfly/geometry/tolerance.hpp"
#include "core/support/seeded_property.hpp"

namespace cellfly::core {
namespace {

// Feasibility by the definition, with no index or search machinery: some disk covers the
// start, some the goal, and overlapping disks (all pairs) connect them.
PlanStatus brute_force_status(const Scenario& sc) {
  const std::size_t n = sc.stations.size();
  std::vector<char> reached(n, 0);
  std::deque<std::size_t> queue;
  bool goal_covered = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (sc.disk(i).contains(sc.start)) {
      reached[i] = 1;
      queue.push_back(i);
    }
    goal_covered = goal_covered || sc.disk(i).contains(sc.goal);
  }
  if (queue.empty()) return PlanStatus::StartUncovered;
  if (!goal_covered) return PlanStatus::GoalUncovered;
  while (!queue.empty()) {
    const std::size_t i = queue.front();
    queue.pop_front();
    if (sc.disk(i).contains(sc.goal)) return PlanStatus::Planned;
    for (std::size_t j = 0; j < n; ++j) {
      if (!reached[j] && geometry::disks_overlap(sc.disk(i), sc.disk(j))) {
        reached[j] = 1;
        queue.push_back(j);
      }
    }
  }
  return PlanStatus::Disconnected;
}

struct InstanceSpec {
  std::uint64_t seed;
  std::size_t stations;
  bool hex;
  bool unequal;
  bool free_endpoints;  // start and goal anywhere in the box, possibly uncovered
  double radius;
  double isd = 800.0;  // hex inter-site distance (near 2 R: nearly tangent neighbours)
};

void showValue(const InstanceSpec& s, std::ostream& os) {
  os << "{seed " << s.seed << ", L " << s.stations << (s.hex ? ", hex" : ", uniform")
     << (s.unequal ? ", unequal radii" : "") << (s.free_endpoints ? ", free endpoints" : "") << ", R " << s.radius
     << "}";
}

Scenario make_instance(const InstanceSpec& spec) {
  LayoutOptions o;
  o.layout = spec.hex ? Layout::Hex : Layout::Uniform;
  o.stations = spec.stations;
  o.radius = spec.radius;
  o.isd = spec.isd;
  if (spec.isd > 1.8 * spec.radius) o.jitter = 0.03;
  Scenario sc = generate_instance(o, spec.seed);
  Rng rng(spec.seed ^ 0xA5A5A5A5ULL);
  if (spec.unequal) {
    for (Station& s : sc.stations) s.radius *= rng.uniform(0.5, 1.5);
  }
  if (spec.free_endpoints) {
    sc.start = {rng.uniform(0.0, 3000.0), rng.uniform(0.0, 3000.0)};
    sc.goal = {rng.uniform(0.0, 3000.0), rng.uniform(0.0, 3000.0)};
  }
  return sc;
}

rc::Gen<InstanceSpec> instances(std::size_t min_stations, std::size_t max_stations) {
  return rc::gen::construct<InstanceSpec>(
      rc::gen::inRange<std::uint64_t>(1, 1'000'000'000), rc::gen::inRange<std::size_t>(min_stations, max_stations + 1),
      rc::gen::arbitrary<bool>(), rc::gen::arbitrary<bool>(), rc::gen::weightedElement<bool>({{4, false}, {1, true}}),
      rc::gen::element(300.0, 400.0, 500.0));
}

// Points within tolerance of a disk count as inside it, so a method may be shorter than the
// optimum by up to twice the tolerance per handover point.
double tolerance(const Scenario& sc, const PlanResult& r) {
  double rmax = 0.0;
  for (const Station& s : sc.stations) rmax = std::max(rmax, s.radius);
  return 1e-9 * r.length + 2.0 * static_cast<double>(sc.stations.size()) * geometry::slack(rmax);
}

TEST(OptimumAgreement, FeasibilityOfEveryMethodMatchesBruteForce) {
  testing::check_seeded(
      [] {
        const Scenario sc = make_instance(*instances(3, 25));
        const PlanStatus expected = brute_force_status(sc);
        visibility::VisibilityPlanner vis;
        baselines::Method1Planner m1;
        baselines::Method2Planner m2({.quantisation = 2});
        paper::PaperPlanner paper;
        RC_ASSERT(vis.plan(sc).status == expected);
        RC_ASSERT(m1.plan(sc).status == expected);
        RC_ASSERT(m2.plan(sc).status == expected);
        try {
          RC_ASSERT(paper.plan(sc).status == expected);
        } catch (const LimitError&) {
          RC_TAG("paper hit its enumeration cap");
        }
        RC_TAG(std::string(to_string(expected)));
      },
      20240612, 200);
}

TEST(OptimumAgreement, BaselinesNeverBeatTheOptimum) {
  testing::check_seeded(
      [] {
        const Scenario sc = make_instance(*instances(5, 30));
        visibility::VisibilityPlanner vis;
        const PlanResult best = vis.plan(sc);
        RC_PRE(best.feasible());
        const double tol = tolerance(sc, best);
        const PlanResult m1 = baselines::Method1Planner().plan(sc);
        RC_ASSERT(m1.length >= best.length - tol);
        RC_ASSERT(m1.stats.converged);
        double previous = std::numeric_limits<double>::infinity();
        for (int q = 1; q <= 16; q *= 2) {
          const PlanResult m2 = baselines::Method2Planner({.quantisation = q}).plan(sc);
          RC_ASSERT(m2.length >= best.length - tol);
          RC_ASSERT(m2.length <= previous + 1e-9 * m2.length);
          previous = m2.length;
        }
        RC_CLASSIFY(m1.length > best.length * (1.0 + 1e-6), "method1 above the optimum");
        RC_CLASSIFY(previous > best.length * (1.0 + 1e-3), "method2(16) above the optimum by 0.1%");
      },
      20240613, 150);
}

// min over every association sequence of the exact P3(B) equals the shortest path in the
// union (docs/math.md section 2 "Association sequences"): two independent computations of the same number.
TEST(OptimumAgreement, BestSequenceEqualsTheUnionOptimumExhaustively) {
  testing::check_seeded(
      [] {
        InstanceSpec spec = *instances(3, 8);
        spec.free_endpoints = false;
        const Scenario sc = make_instance(spec);
        visibility::VisibilityPlanner vis;
        const PlanResult best = vis.plan(sc);
        RC_PRE(best.feasible());
        const AssociationGraph graph(sc);
        paper::SequenceSearchOptions all;
        all.branch_and_bound = false;
        all.iteration.max_iterations = 1;
        const paper::SequenceSearchResult every = paper::search_sequences(sc, graph, all);
        double least = std::numeric_limits<double>::infinity();
        for (const paper::EvaluatedSequence& e : every.evaluated) {
          const auto exact = sequence_exact::solve_sequence_exactly(make_sequence_problem(sc, e.sequence));
          RC_LOG() << "sequence of " << e.sequence.size() << ": length " << exact.length << " bound "
                   << exact.lower_bound << "\n";
          RC_ASSERT(exact.length - exact.lower_bound <= 1e-8 * exact.length);
          least = std::min(least, exact.length);
        }
        RC_ASSERT(std::abs(least - best.length) <= tolerance(sc, best));
        RC_CLASSIFY(every.evaluated.size() > 10, "more than 10 sequences");
      },
      20240614, 150);
}

// The paper's planner with branch and bound: never below the optimum, and equal to it on
// most instances. Where it is longer, the gap is reported and attributed: "iteration" when
// the exact optimum of its own sequence is the global optimum (the alternating iteration
// stopped short), "sequence" when that sequence itself is worse (the search, misled by the
// iteration's lengths, kept a worse sequence).
TEST(OptimumAgreement, PaperPlannerAgainstTheOptimum) {
  int equal = 0;
  int total = 0;
  int iteration = 0;
  int sequence = 0;
  int above_1e9 = 0;
  double worst = 0.0;
  for (std::uint64_t index = 0; index < 120; ++index) {
    const std::uint64_t seed = instance_seed(20240615, index);
    // Uniform and hexagonal layouts, every third with unequal radii, every fourth a hexagonal
    // layout of nearly tangent neighbours (inter-site distance 970 m for R = 500 m).
    InstanceSpec spec{seed, 10 + index % 11, index % 2 == 1, index % 3 == 0, false, 500.0};
    if (index % 4 == 3) spec.isd = 970.0;
    const Scenario sc = make_instance(spec);
    visibility::VisibilityPlanner vis;
    const PlanResult best = vis.plan(sc);
    if (!best.feasible()) continue;
    paper::SequenceSearchOptions capped;
    capped.max_expansions = 5000;  // keeps the test fast; capped instances are reported
    paper::PaperPlanner paper(capped);
    PlanResult p;
    try {
      p = paper.plan(sc);
    } catch (const LimitError&) {
      std::printf("  %s: paper hit its enumeration cap (5000 partial sequences)\n", sc.name.c_str());
      continue;
    }
    ++total;
    ASSERT_TRUE(p.feasible());
    worst = std::max(worst, p.length / best.length - 1.0);
    above_1e9 += p.length > best.length * (1.0 + 1e-9) ? 1 : 0;
    EXPECT_GE(p.length, best.length - tolerance(sc, best)) << sc.name;
    if (p.length <= best.length * (1.0 + 1e-6)) {
      ++equal;
      continue;
    }
    const double own = sequence_exact::solve_sequence_exactly(make_sequence_problem(sc, p.sequence)).length;
    const bool iteration_short = own <= best.length * (1.0 + 1e-9);
    (iteration_short ? iteration : sequence) += 1;
    std::printf("  %s%s: paper %.6f, optimum %.6f (+%.3g%%), exact for its sequence %.6f: %s\n", sc.name.c_str(),
                spec.unequal ? " (unequal radii)" : "", p.length, best.length, 100.0 * (p.length / best.length - 1.0),
                own, iteration_short ? "iteration stopped short" : "search kept a worse sequence");
  }
  std::printf(
      "paper == optimum (1e-6) on %d of %d feasible instances; longer: %d iteration, %d sequence; "
      "above 1e-9: %d; largest relative excess %.3g\n",
      equal, total, iteration, sequence, above_1e9, worst);
  EXPECT_GT(total, 40);
  EXPECT_GE(equal, total / 2);
}

}  // namespace
}  // namespace cellfly::core
