#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "cellfly/core/baselines/method1_planner.hpp"
#include "cellfly/core/baselines/method2_planner.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"

namespace cellfly::core::baselines {
namespace {

Scenario with_radii(const std::vector<Vec2>& centres, const std::vector<double>& radii, Vec2 s, Vec2 t) {
  Scenario sc = make_scenario(centres, 1.0, s, t);
  for (std::size_t i = 0; i < radii.size(); ++i) sc.stations[i].radius = radii[i];
  return sc;
}

// Two routes from s = (0,0) in A (0,0) r=1.2 to t = (4,0) in D (4,0) r=1.2: over B1 (2,1.2)
// r=1.2 (centre path 2 sqrt(4 + 1.44)) or under B2 (2,-1.5) r=2 (centre path
// 2 sqrt(4 + 2.25) = 5). Method I takes B1. B2 covers y = 0 for x in [0.68, 3.32], so the
// straight line (length 4) is the optimum. Over B1 the path turns at the lower corners of
// the lenses, c1 = (1,0.6) + h (0.6,-1)/|(0.6,-1)| with h = sqrt(1.44 - 1.36) and its
// mirror image, length 2 |c1| + (4 - 2 c1.x) = 2.4 + 4 - 2 c1.x.
Scenario two_routes() {
  return with_radii({{0.0, 0.0}, {2.0, 1.2}, {2.0, -1.5}, {4.0, 0.0}}, {1.2, 1.2, 2.0, 1.2}, {0.0, 0.0}, {4.0, 0.0});
}

TEST(Method1, PicksTheCentreDistanceSequence) {
  const Scenario sc = two_routes();
  EXPECT_EQ(method1_sequence(sc, AssociationGraph(sc)), (std::vector<int>{0, 1, 3}));
  Method1Planner planner;
  const PlanResult r = planner.plan(sc);
  ASSERT_TRUE(r.feasible());
  const Vec2 c1 = Vec2(1.0, 0.6) + std::sqrt(0.08) * Vec2(0.6, -1.0).normalized();
  EXPECT_NEAR(r.length, 2.4 + 4.0 - 2.0 * c1.x(), 1e-9);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1, 3}));
  EXPECT_TRUE(r.stats.converged);
  ASSERT_EQ(r.handovers.size(), 2u);
  EXPECT_NEAR(r.handovers[0].point.x(), c1.x(), 1e-9);
  EXPECT_NEAR(r.handovers[0].point.y(), c1.y(), 1e-9);
  EXPECT_EQ(r.handovers[0].kind, HandoverKind::Turning);
  // The optimum and the paper's search over all sequences take B2 and fly straight.
  visibility::VisibilityPlanner vis;
  EXPECT_NEAR(vis.plan(sc).length, 4.0, 1e-12);
  paper::PaperPlanner paper;
  const PlanResult p = paper.plan(sc);
  EXPECT_NEAR(p.length, 4.0, 1e-9);
  EXPECT_EQ(p.sequence, (std::vector<int>{0, 2, 3}));
}

TEST(Method1, InfeasibleCases) {
  Method1Planner planner;
  EXPECT_EQ(planner.plan(make_scenario({{0.0, 0.0}}, 1.0, {3.0, 0.0}, {0.0, 0.0})).status, PlanStatus::StartUncovered);
  EXPECT_EQ(planner.plan(make_scenario({{0.0, 0.0}}, 1.0, {0.0, 0.0}, {3.0, 0.0})).status, PlanStatus::GoalUncovered);
  EXPECT_EQ(planner.plan(make_scenario({{0.0, 0.0}, {2.1, 0.0}}, 1.0, {0.0, 0.0}, {2.1, 0.0})).status,
            PlanStatus::Disconnected);
  const PlanResult same = planner.plan(make_scenario({{0.0, 0.0}}, 1.0, {0.2, 0.0}, {0.2, 0.0}));
  ASSERT_TRUE(same.feasible());
  EXPECT_EQ(same.length, 0.0);
}

TEST(Method2, DyadicParametersAreNested) {
  EXPECT_EQ(dyadic_parameters(1), (std::vector<double>{0.5}));
  EXPECT_EQ(dyadic_parameters(5), (std::vector<double>{0.5, 0.0, 1.0, 0.25, 0.75}));
  EXPECT_EQ(dyadic_parameters(8), (std::vector<double>{0.5, 0.0, 1.0, 0.25, 0.75, 0.125, 0.375, 0.625}));
  const std::vector<double> big = dyadic_parameters(64);
  const std::vector<double> small = dyadic_parameters(33);
  EXPECT_TRUE(std::equal(small.begin(), small.end(), big.begin()));
  std::vector<double> sorted = big;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
}

TEST(Method2, LensPoints) {
  // Unit disks at (0,0), (1.6,0): chord from (0.8,0.6) (left of the centre line) to (0.8,-0.6).
  const std::vector<Vec2> p = quantise_lens({{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}, 3);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0].y(), 0.0, 1e-12);
  EXPECT_NEAR(p[1].y(), 0.6, 1e-12);
  EXPECT_NEAR(p[2].y(), -0.6, 1e-12);
  EXPECT_EQ(quantise_lens({{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}, 8).size(), 1u);  // tangent
  EXPECT_TRUE(quantise_lens({{0.0, 0.0}, 1.0}, {{0.1, 0.0}, 0.5}, 8).empty());   // nested
}

// Below the waist of unit disks at (0,0), (1.6,0) from (0,-0.9) to (1.6,-0.9): with Q = 1 and
// 2 the path goes through the chord's middle (0.8,0), length 2 sqrt(0.8^2 + 0.9^2); from
// Q = 3 on the lower corner (0.8,-0.6) is a vertex and the answer is the optimum 2 sqrt(0.73).
TEST(Method2, CornerAppearsAtQThree) {
  const Scenario sc = make_scenario({{0.0, 0.0}, {1.6, 0.0}}, 1.0, {0.0, -0.9}, {1.6, -0.9});
  for (int q : {1, 2})
    EXPECT_NEAR(Method2Planner({.quantisation = q}).plan(sc).length, 2.0 * std::sqrt(1.45), 1e-12) << q;
  for (int q : {3, 8})
    EXPECT_NEAR(Method2Planner({.quantisation = q}).plan(sc).length, 2.0 * std::sqrt(0.73), 1e-12) << q;
}

// The straight line from (-0.5,-0.3) to (2,0.35) crosses the chord x = 0.75 of unit disks at
// (0,0), (1.5,0) at y = 0.025, not a dyadic point of the chord: the length approaches the
// straight distance as Q grows, never below it, and does not increase.
TEST(Method2, ApproachesTheOptimumAsQGrows) {
  const Scenario sc = make_scenario({{0.0, 0.0}, {1.5, 0.0}}, 1.0, {-0.5, -0.3}, {2.0, 0.35});
  const double optimum = std::sqrt(2.5 * 2.5 + 0.65 * 0.65);
  double previous = std::numeric_limits<double>::infinity();
  double error_at_3 = 0.0;
  for (int q = 1; q <= 1024; q *= 2) {
    const double length = Method2Planner({.quantisation = q + 1}).plan(sc).length;
    EXPECT_GE(length, optimum - 1e-12);
    EXPECT_LE(length, previous + 1e-12);
    previous = length;
    if (q == 2) error_at_3 = length - optimum;
  }
  EXPECT_GT(error_at_3, 1e-4);
  EXPECT_LT(previous - optimum, 1e-6);  // chord spacing 1.3e-3: error of order spacing^2
}

TEST(Method2, UnequalRadiiAndStartEqualsGoal) {
  const Scenario nested = with_radii({{0.0, 0.0}, {1.0, 0.0}, {3.2, 0.0}}, {2.0, 0.5, 1.5}, {-1.0, 0.0}, {4.0, 0.0});
  // The chord of A and C at x = 11.99/6.4 holds (x, 0) at its middle: straight, length 5.
  const PlanResult r = Method2Planner({.quantisation = 1}).plan(nested);
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, 5.0, 1e-12);
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 2}));
  const PlanResult same = Method2Planner().plan(make_scenario({{0.0, 0.0}}, 1.0, {0.2, 0.0}, {0.2, 0.0}));
  ASSERT_TRUE(same.feasible());
  EXPECT_EQ(same.length, 0.0);
  EXPECT_EQ(same.sequence, (std::vector<int>{0}));
}

TEST(Method2, InfeasibleCases) {
  Method2Planner planner;
  EXPECT_EQ(planner.plan(make_scenario({{0.0, 0.0}}, 1.0, {3.0, 0.0}, {0.0, 0.0})).status, PlanStatus::StartUncovered);
  EXPECT_EQ(planner.plan(make_scenario({{0.0, 0.0}}, 1.0, {0.0, 0.0}, {3.0, 0.0})).status, PlanStatus::GoalUncovered);
  EXPECT_EQ(planner.plan(make_scenario({{0.0, 0.0}, {2.1, 0.0}}, 1.0, {0.0, 0.0}, {2.1, 0.0})).status,
            PlanStatus::Disconnected);
  // Tangent disks: the touching point is the only lens point, for every Q.
  const PlanResult t = planner.plan(make_scenario({{0.0, 0.0}, {2.0, 0.0}}, 1.0, {-0.5, 0.3}, {2.5, -0.3}));
  ASSERT_TRUE(t.feasible());
  EXPECT_NEAR(t.length, 2.0 * std::sqrt(2.34), 1e-9);
}

TEST(Method2, LimitsAndBadOptions) {
  EXPECT_THROW(Method2Planner({.quantisation = 0}), std::invalid_argument);
  const Scenario sc = make_scenario({{0.0, 0.0}, {1.5, 0.0}, {0.7, 1.0}}, 1.0, {0.0, 0.0}, {1.5, 0.0});
  EXPECT_THROW(Method2Planner({.quantisation = 1 << 30}).plan(sc), LimitError);
  EXPECT_THROW(Method2Planner({.quantisation = 10000, .max_points = 20'000'000, .max_edges = 1'000'000}).plan(sc),
               LimitError);
  try {
    Method2Planner({.quantisation = 1 << 30}).plan(sc);
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("lower --q"), std::string::npos) << e.what();
  }
}

struct HandLayout {
  const char* name;
  Scenario scenario;
  double optimum;  // by hand (derivations in visibility_planner_test.cpp)
};

std::vector<HandLayout> hand_layouts() {
  std::vector<HandLayout> out;
  std::vector<Vec2> ring;
  for (int k = 0; k < 8; ++k)
    ring.emplace_back(2.0 * std::cos(k * std::numbers::pi / 4.0), 2.0 * std::sin(k * std::numbers::pi / 4.0));
  const double s8 = std::sin(std::numbers::pi / 8.0);
  const double rho = 2.0 * std::cos(std::numbers::pi / 8.0) - std::sqrt(1.0 - 4.0 * s8 * s8);
  const Vec2 v2(rho * std::cos(5.0 * std::numbers::pi / 8.0), rho * std::sin(5.0 * std::numbers::pi / 8.0));
  out.push_back({"hole", make_scenario(ring, 1.0, {-2.0, 0.0}, {2.0, 0.0}),
                 2.0 * (v2 - Vec2(-2.0, 0.0)).norm() + 2.0 * std::abs(v2.x())});
  out.push_back({"corridor", make_scenario({{0.0, 0.0}, {1.6, 0.0}, {1.6, 1.6}}, 1.0, {-0.9, 0.0}, {1.6, 2.5}),
                 2.0 * std::sqrt(3.25) + std::sqrt(0.08)});
  out.push_back(
      {"nested", with_radii({{0.0, 0.0}, {1.0, 0.0}, {3.2, 0.0}}, {2.0, 0.5, 1.5}, {-1.0, 0.0}, {4.0, 0.0}), 5.0});
  const Vec2 c(0.87, -std::sqrt(1.0 - 0.87 * 0.87));
  out.push_back({"unequal-corner",
                 with_radii({{0.0, 0.0}, {0.3, 0.0}, {1.5, 0.0}}, {1.0, 0.3, 0.8}, {0.0, -0.9}, {1.5, -0.7}),
                 (c - Vec2(0.0, -0.9)).norm() + (Vec2(1.5, -0.7) - c).norm()});
  out.push_back(
      {"tangent", make_scenario({{0.0, 0.0}, {2.0, 0.0}}, 1.0, {-0.5, 0.3}, {2.5, -0.3}), 2.0 * std::sqrt(2.34)});
  out.push_back({"on-boundary", make_scenario({{0.0, 0.0}, {1.5, 0.0}}, 1.0, {-1.0, 0.0}, {2.5, 0.0}), 3.5});
  out.push_back({"start-is-goal", make_scenario({{0.0, 0.0}, {1.5, 0.0}}, 1.0, {1.2, 0.1}, {1.2, 0.1}), 0.0});
  return out;
}

// Every method on every hand layout: a path in association form, never shorter than the
// optimum; the exact methods and the paper's search at the optimum, Method II close at large Q.
TEST(HandLayouts, EveryMethod) {
  for (const HandLayout& h : hand_layouts()) {
    std::vector<std::pair<std::string, std::unique_ptr<Planner>>> planners;
    planners.emplace_back("visibility", std::make_unique<visibility::VisibilityPlanner>());
    planners.emplace_back("paper", std::make_unique<paper::PaperPlanner>());
    planners.emplace_back("method1", std::make_unique<Method1Planner>());
    planners.emplace_back("method2 Q=8", std::make_unique<Method2Planner>(Method2Options{.quantisation = 8}));
    planners.emplace_back("method2 Q=257", std::make_unique<Method2Planner>(Method2Options{.quantisation = 257}));
    for (auto& [label, planner] : planners) {
      const PlanResult r = planner->plan(h.scenario);
      ASSERT_TRUE(r.feasible()) << h.name << " " << label;
      EXPECT_EQ(r.waypoints.size(), r.sequence.size() + 1) << h.name << " " << label;
      EXPECT_GE(r.length, h.optimum - 1e-9) << h.name << " " << label;
      if (label == "visibility" || label == "paper") {
        EXPECT_NEAR(r.length, h.optimum, 1e-9 * (1.0 + h.optimum)) << h.name << " " << label;
      }
      if (label == "method2 Q=257") {
        EXPECT_LE(r.length, h.optimum * (1.0 + 1e-4) + 1e-12) << h.name;
      }
    }
  }
}

TEST(Registry, BaselinesByName) {
  for (const char* name : {"visibility", "method1", "method2"}) {
    const auto planner = make_planner(name);
    EXPECT_EQ(planner->name(), name);
    EXPECT_NEAR(planner->plan(make_scenario({{0.0, 0.0}, {1.5, 0.0}}, 1.0, {-0.5, 0.0}, {2.0, 0.0})).length, 2.5,
                1e-12);
  }
  MethodParameters o;
  o.set("quantisation", 1LL);
  const Scenario sc = make_scenario({{0.0, 0.0}, {1.6, 0.0}}, 1.0, {0.0, -0.9}, {1.6, -0.9});
  EXPECT_NEAR(make_planner("method2", o)->plan(sc).length, 2.0 * std::sqrt(1.45), 1e-12);
}

}  // namespace
}  // namespace cellfly::core::baselines
