#include <gtest/gtest.h>

#include <vector>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/global/global_planner.hpp"
#include "cellfly/core/planner_registry.hpp"

namespace cellfly::core {
namespace {

// Pairs on one hexagonal network: covered points near stations, a pair that is one point,
// and an uncovered goal far outside the layout.
std::vector<Query> some_queries(const Scenario& sc) {
  std::vector<Query> q;
  const std::size_t n = sc.stations.size();
  for (std::size_t i = 0; i < 5; ++i) {
    const Vec2 a = sc.stations[(7 * i) % n].position + Vec2(30.0, -20.0);
    const Vec2 b = sc.stations[(7 * i + n / 2) % n].position + Vec2(-40.0, 10.0);
    q.push_back({a, b});
  }
  q.push_back({sc.stations[0].position, sc.stations[0].position});
  q.push_back({sc.start, Vec2(1e7, 1e7)});
  return q;
}

Scenario network() {
  LayoutOptions o;
  o.layout = Layout::Hex;
  o.stations = 40;
  o.isd = 900.0;
  o.radius = 500.0;
  return generate_instance(o, 11);
}

// Identical: the network is built the same way each time (tests/geometry/
// decomposition_determinism_test.cpp) and a query does not depend on earlier ones.
void expect_same(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.status, b.status);
  if (!a.feasible()) return;
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.waypoints, b.waypoints);
  ASSERT_EQ(a.handovers.size(), b.handovers.size());
  for (std::size_t k = 0; k < a.handovers.size(); ++k) {
    EXPECT_EQ(a.handovers[k].point, b.handovers[k].point);
    EXPECT_EQ(a.handovers[k].kind, b.handovers[k].kind);
  }
}

// One preprocessing for all queries gives what separate plans give.
TEST(PlanQueries, GlobalEqualsOnePlanPerQuery) {
  const Scenario sc = network();
  const auto queries = some_queries(sc);
  global::GlobalPlanner planner;
  const std::vector<PlanResult> many = planner.plan_queries(sc, queries);
  ASSERT_EQ(many.size(), queries.size());
  int feasible = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    Scenario one = sc;
    one.start = queries[i].start;
    one.goal = queries[i].goal;
    SCOPED_TRACE(i);
    expect_same(many[i], planner.plan(one));
    feasible += many[i].feasible() ? 1 : 0;
  }
  EXPECT_GE(feasible, 4);  // the instance is mostly connected: the comparison is not vacuous
  EXPECT_EQ(many.back().status, PlanStatus::GoalUncovered);
}

// The default (one plan per query) and global agree on the optimum.
TEST(PlanQueries, VisibilityDefaultAgreesWithGlobal) {
  const Scenario sc = network();
  const auto queries = some_queries(sc);
  const auto exact = make_planner("visibility")->plan_queries(sc, queries);
  const auto fast = make_planner("global")->plan_queries(sc, queries);
  ASSERT_EQ(exact.size(), queries.size());
  ASSERT_EQ(fast.size(), queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(exact[i].status, fast[i].status);
    if (exact[i].feasible()) {
      EXPECT_NEAR(exact[i].length, fast[i].length, 1e-9 * exact[i].length);
    }
  }
}

}  // namespace
}  // namespace cellfly::core
