#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <numeric>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/paper/paper_planner.hpp"

namespace cellfly::core {
namespace {

// Brute-force feasibility: union-find over all O(L^2) pairs, independent of the grid.
PlanStatus brute_force_feasibility(const Scenario& sc) {
  const std::size_t n = sc.stations.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d = (sc.stations[i].position - sc.stations[j].position).norm();
      if (d <= sc.stations[i].radius + sc.stations[j].radius) parent[find(i)] = find(j);
    }
  }
  std::vector<std::size_t> starts;
  std::vector<std::size_t> goals;
  for (std::size_t i = 0; i < n; ++i) {
    if ((sc.start - sc.stations[i].position).norm() <= sc.stations[i].radius) starts.push_back(i);
    if ((sc.goal - sc.stations[i].position).norm() <= sc.stations[i].radius) goals.push_back(i);
  }
  if (starts.empty()) return PlanStatus::StartUncovered;
  if (goals.empty()) return PlanStatus::GoalUncovered;
  for (std::size_t s : starts) {
    for (std::size_t g : goals) {
      if (find(s) == find(g)) return PlanStatus::Planned;
    }
  }
  return PlanStatus::Disconnected;
}

Scenario random_instance(std::size_t stations, std::uint64_t seed, bool hex) {
  LayoutOptions o;
  o.stations = stations;
  o.layout = hex ? Layout::Hex : Layout::Uniform;
  return generate_instance(o, seed);
}

RC_GTEST_PROP(PaperProperties, PathIsValidAndNeverBelowStraightLine, ()) {
  const auto stations = *rc::gen::inRange<std::size_t>(1, 21);
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1ULL << 62);
  const bool hex = *rc::gen::arbitrary<bool>();
  const Scenario sc = random_instance(stations, seed, hex);
  paper::PaperPlanner planner;
  const PlanResult r = planner.plan(sc);
  RC_ASSERT(r.status == brute_force_feasibility(sc));
  RC_CLASSIFY(r.feasible(), "feasible");
  if (!r.feasible()) return;
  RC_ASSERT(r.waypoints.size() == r.sequence.size() + 1);
  RC_ASSERT(r.waypoints.front() == sc.start);
  RC_ASSERT(r.waypoints.back() == sc.goal);
  for (std::size_t n = 0; n < r.sequence.size(); ++n) {
    const Disk d = sc.disk(static_cast<std::size_t>(r.sequence[n]));
    // A segment lies in a disk iff both ends do; tolerance: 1e-9 relative.
    RC_ASSERT((r.waypoints[n] - d.center).norm() <= d.radius * (1 + 1e-9));
    RC_ASSERT((r.waypoints[n + 1] - d.center).norm() <= d.radius * (1 + 1e-9));
  }
  RC_ASSERT(r.length >= (sc.goal - sc.start).norm() * (1 - 1e-12));
  RC_ASSERT(std::abs(r.length - polyline_length(r.waypoints)) <= 1e-9 * std::max(1.0, r.length));
}

struct TwoPlans {
  PlanResult a;
  PlanResult b;
  paper::SequenceSearchResult search_a;
};

// The same scenario planned with two option sets; their status must agree, and when
// feasible, their lengths to 1e-9 relative.
TwoPlans plan_twice_and_compare(const Scenario& sc, const paper::SequenceSearchOptions& a,
                                const paper::SequenceSearchOptions& b) {
  paper::PaperPlanner first(a);
  paper::PaperPlanner second(b);
  TwoPlans r{first.plan(sc), second.plan(sc), {}};
  r.search_a = first.last_search();
  RC_ASSERT(r.a.status == r.b.status);
  RC_CLASSIFY(r.a.feasible(), "feasible");
  if (r.a.feasible()) RC_ASSERT(std::abs(r.a.length - r.b.length) <= 1e-9 * r.b.length);
  return r;
}

RC_GTEST_PROP(PaperProperties, BranchAndBoundEqualsExhaustiveEnumeration, ()) {
  const auto stations = *rc::gen::inRange<std::size_t>(1, 11);
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1ULL << 62);
  paper::SequenceSearchOptions exhaustive;
  exhaustive.branch_and_bound = false;
  const TwoPlans r = plan_twice_and_compare(random_instance(stations, seed, false), {}, exhaustive);
  RC_ASSERT(r.a.stats.sequences_evaluated <= r.b.stats.sequences_evaluated);
}

// The union-optimum floor and its seeded incumbents change which partial sequences are
// expanded, never the answer; and the floor is never above the answer.
RC_GTEST_PROP(PaperProperties, OptimumFloorKeepsTheAnswer, ()) {
  const auto stations = *rc::gen::inRange<std::size_t>(1, 15);
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1ULL << 62);
  const bool hex = *rc::gen::arbitrary<bool>();
  paper::SequenceSearchOptions without_floor;
  without_floor.optimum_floor = false;
  const TwoPlans r = plan_twice_and_compare(random_instance(stations, seed, hex), {}, without_floor);
  if (!r.a.feasible()) return;
  RC_ASSERT(r.search_a.floor > 0.0);
  RC_ASSERT(r.search_a.floor <= r.a.length);
}

RC_GTEST_PROP(PaperProperties, AssociationGraphMatchesAllPairs, ()) {
  const auto stations = *rc::gen::inRange<std::size_t>(1, 40);
  const Scenario sc =
      random_instance(stations, *rc::gen::inRange<std::uint64_t>(0, 1ULL << 62), *rc::gen::arbitrary<bool>());
  const AssociationGraph g(sc);
  for (std::size_t i = 0; i < stations; ++i) {
    std::vector<int> expected;
    for (std::size_t j = 0; j < stations; ++j) {
      if (i != j && geometry::disks_overlap(sc.disk(i), sc.disk(j))) expected.push_back(static_cast<int>(j));
    }
    RC_ASSERT(g.neighbours(static_cast<int>(i)) == expected);
  }
}

}  // namespace
}  // namespace cellfly::core
