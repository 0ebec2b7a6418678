// Degenerate configurations with hand-computed optima, for every exact method: a disk inside
// another touching it where a third is tangent to both, three circles through one point, two
// tangent disks with a third through the tangency point, and a lens thinner than the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cellfly/core/global/global_network.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "support/exact_path_violation.hpp"
#include "support/plan_invariants.hpp"

namespace cellfly::core::global {
namespace {

using cellfly::testing::exact_path_violation;

Scenario scenario(const std::vector<Vec2>& centres, const std::vector<double>& radii, Vec2 start, Vec2 goal) {
  Scenario sc;
  for (std::size_t i = 0; i < centres.size(); ++i)
    sc.stations.push_back({"g" + std::to_string(i), centres[i], radii[i]});
  sc.start = start;
  sc.goal = goal;
  return sc;
}

// Every exact method (global with both searches, visibility, the paper's planner) gives the
// expected status and length (1e-9 relative), a path inside the coverage, and no fallback.
void expect_all_methods(const Scenario& sc, PlanStatus status, double length) {
  std::vector<std::pair<std::string, PlanResult>> answers;
  for (const auto search : {GlobalOptions::Search::Intervals, GlobalOptions::Search::Corners}) {
    GlobalOptions options;
    options.search = search;
    options.landmarks_from_corners = 0;
    const GlobalNetwork net(sc, options);
    EXPECT_FALSE(net.degenerate()) << net.degenerate_reason();
    answers.emplace_back(search == GlobalOptions::Search::Intervals ? "global/intervals" : "global/corners",
                         net.query(sc.start, sc.goal));
  }
  answers.emplace_back("visibility", visibility::VisibilityPlanner().plan(sc));
  answers.emplace_back("paper", paper::PaperPlanner().plan(sc));
  for (const auto& [name, r] : answers) {
    SCOPED_TRACE(name);
    EXPECT_EQ(r.status, status) << to_string(r.status);
    EXPECT_EQ(r.stats.fallbacks, 0);
    if (!r.feasible()) continue;
    EXPECT_NEAR(r.length, length, 1e-9 * length);
    EXPECT_EQ(cellfly::testing::plan_violation(sc, r), "");
    if (r.feasible()) {
      EXPECT_EQ(exact_path_violation(sc, r), 0.0) << "the path leaves the coverage";
    }
  }
}

TEST(DegenerateExamples, InnerTangentDiskWhereAThirdTouchesBoth) {
  // (0,0) r 5 holds (3,0) r 2, both touching (7,0) r 2 at (5,0): the only passage.
  const Scenario sc = scenario({{0, 0}, {3, 0}, {7, 0}}, {5, 2, 2}, {-2, 1}, {8, 1});
  expect_all_methods(sc, PlanStatus::Planned, std::sqrt(50.0) + std::sqrt(10.0));
}

TEST(DegenerateExamples, ThreeCirclesThroughTheOrigin) {
  // r 5 at (5,0), (0,5), (3,-4): the segment (10,0) -> (0,10) passes the second crossing point
  // (5,5) of the first two circles and stays covered.
  const std::vector<Vec2> centres{{5, 0}, {0, 5}, {3, -4}};
  expect_all_methods(scenario(centres, {5, 5, 5}, {10, 0}, {0, 10}), PlanStatus::Planned, std::sqrt(200.0));
  // (-1, 0) lies in none of the disks (distances 6, sqrt 26, sqrt 32).
  expect_all_methods(scenario(centres, {5, 5, 5}, {-1, 0}, {0, 10}), PlanStatus::StartUncovered, 0.0);
  // (6,-8) + s (-6, 18): the third disk holds s in [0, 1/2], the first [1/6, 2/3], the second
  // [1/2, 1] (roots of 2 s^2 - s = 0, 9 s^2 - 7.5 s + 1 = 0, 2 s^2 - 3 s + 1 = 0): straight.
  expect_all_methods(scenario(centres, {5, 5, 5}, {6, -8}, {0, 10}), PlanStatus::Planned, std::sqrt(360.0));
}

TEST(DegenerateExamples, TangentPairWithAThirdThroughTheTangencyPoint) {
  const std::vector<Vec2> centres{{-5, 0}, {5, 0}, {0, 5}};
  // Along the x axis the two tangent disks cover [-10, 0] and [0, 10]: straight, length 20.
  expect_all_methods(scenario(centres, {5, 5, 5}, {-10, 0}, {10, 0}), PlanStatus::Planned, 20.0);
  // Below the axis the third disk adds nothing: through the tangency point, 2 sqrt(50).
  expect_all_methods(scenario(centres, {5, 5, 5}, {-5, -5}, {5, -5}), PlanStatus::Planned, 2.0 * std::sqrt(50.0));
}

TEST(DegenerateExamples, CirclesThroughOnePointNeverGiveAnUncoveredPath) {
  // All three circles pass through the origin; the straight segment leaves the coverage by up
  // to 16 m, and the optimum bends at the origin: |start| + |goal| = 650 + sqrt(282500).
  const Scenario sc = scenario({{312, 91}, {-600, -250}, {-390, -520}}, {325, 650, 650}, {-600, -250}, {400, 350});
  expect_all_methods(sc, PlanStatus::Planned, 650.0 + std::sqrt(282500.0));
}

TEST(DegenerateExamples, CirclesOfOnePencilThroughIrrationalPoints) {
  // (0,0) r 4, (3,0) r 2 and (7,0) r 4 all pass through (3.5, +-sqrt(3.75)) (the second lies in
  // the union of the others). Along y = 1 the first covers |x| <= sqrt 15, the third
  // |x - 7| <= sqrt 15: the segment (-2, 1) -> (8, 1) is covered, length 10.
  const std::vector<Vec2> line{{0, 0}, {3, 0}, {7, 0}};
  expect_all_methods(scenario(line, {4, 2, 4}, {-2, 1}, {8, 1}), PlanStatus::Planned, 10.0);
  // Along y = 3.4 the first covers |x| <= sqrt(4.44) < 3.5 and the third 7 - x <= sqrt(4.44):
  // the path crosses x = 3.5 on the common chord, bending at its upper end (3.5, sqrt 3.75),
  // 5.5 from either end in x.
  const double bend = 2.0 * std::sqrt(5.5 * 5.5 + std::pow(3.4 - std::sqrt(3.75), 2));
  expect_all_methods(scenario(line, {4, 2, 4}, {-2, 3.4}, {9, 3.4}), PlanStatus::Planned, bend);
  // A fourth disk (3.5, -6) r 3 below the line makes the triangulation two-dimensional and
  // adds nothing above it.
  const std::vector<Vec2> planar{{0, 0}, {3, 0}, {7, 0}, {3.5, -6}};
  expect_all_methods(scenario(planar, {4, 2, 4, 3}, {-2, 1}, {8, 1}), PlanStatus::Planned, 10.0);
  expect_all_methods(scenario(planar, {4, 2, 4, 3}, {-2, 3.4}, {9, 3.4}), PlanStatus::Planned, bend);
}

TEST(DegenerateExamples, LensThinnerThanTheToleranceKeepsItsLength) {
  // r 500 at 0 and at d = 1000 - 2^-22 (an overlap of 2.4e-7 m, below the 1e-6 m slack): the
  // lens's corners are (d/2, +-h), h = sqrt(500^2 - (d/2)^2) ~ 1.09 cm, and the path from
  // (0, 400) to (d, 400) bends at the upper corner.
  const double d = 1000.0 - std::ldexp(1.0, -22);
  const long double half = 0.5L * d;
  const long double h = std::sqrt(500.0L * 500.0L - half * half);
  const long double expected = 2.0L * std::sqrt(half * half + (400.0L - h) * (400.0L - h));
  const Scenario sc = scenario({{0, 0}, {d, 0}}, {500, 500}, {0, 400}, {d, 400});
  expect_all_methods(sc, PlanStatus::Planned, static_cast<double>(expected));
}

// A corner of circles a and b (integer centres and radii, exact in long double): the one nearer
// to `near`.
Vec2 corner_near(const Vec2& ca, long double ra, const Vec2& cb, long double rb, const Vec2& near) {
  const long double dx = cb.x() - ca.x();
  const long double dy = cb.y() - ca.y();
  const long double d2 = dx * dx + dy * dy;
  const long double t = (d2 + ra * ra - rb * rb) / (2.0L * d2);  // the foot, along the centre line
  const long double h = std::sqrt(ra * ra / d2 - t * t);         // the half-height over d
  const long double fx = ca.x() + t * dx;
  const long double fy = ca.y() + t * dy;
  const Vec2 one(static_cast<double>(fx - h * dy), static_cast<double>(fy + h * dx));
  const Vec2 two(static_cast<double>(fx + h * dy), static_cast<double>(fy - h * dx));
  return (one - near).norm() < (two - near).norm() ? one : two;
}

TEST(DegenerateExamples, ShortChordNearATangencyAtAMillionMetres) {
  // g3 (451, 529) r 64 and g5 (835, 17) r 576 touch at (489.4, 477.8) (centres 640 = 64 + 576
  // apart), 1.97 m inside g6 (1283, 721) r 832. From (323, 977) in g4 to (451, -47) in g5 the
  // optimum crosses there: it bends at the corners of circle g6 with g3 and with g5 near the
  // tangency point, 4.0 cm apart, joined by a chord of g6 (g2 and g4 touch at (-253, 849)
  // elsewhere). At 1e6 m the chord grazes g6 at 2.4e-5 rad and its rounded ends lie up to
  // 1e-10 m off the circle: along the segment a tolerance of 2 slacks lost it, and visibility
  // answered `disconnected`. The length from the corners (50 digits: 1051.69876858625906903509).
  const std::vector<Vec2> centres{{-253, -111}, {323, 209}, {-317, 849}, {451, 529},
                                  {195, 849},   {835, 17},  {1283, 721}, {131, -111}};
  const std::vector<double> radii{448, 64, 64, 64, 448, 576, 832, 256};
  const Vec2 start(323, 977);
  const Vec2 goal(451, -47);
  const Vec2 touch(489.4, 477.8);
  const Vec2 a = corner_near(centres[3], 64, centres[6], 832, touch);
  const Vec2 b = corner_near(centres[5], 576, centres[6], 832, touch);
  const double length = (a - start).norm() + (b - a).norm() + (goal - b).norm();
  EXPECT_NEAR(length, 1051.69876858625906903509, 1e-12 * length);
  EXPECT_NEAR((b - a).norm(), 0.0401018656003906, 1e-12);
  expect_all_methods(scenario(centres, radii, start, goal), PlanStatus::Planned, length);
  // Where it was found: moved by (1e6, -1e6), every coordinate still an integer (exact).
  const Vec2 offset(1.0e6, -1.0e6);
  std::vector<Vec2> far = centres;
  for (Vec2& c : far) c += offset;
  expect_all_methods(scenario(far, radii, start + offset, goal + offset), PlanStatus::Planned, length);
}

TEST(DegenerateExamples, UnbuildableNetworksFallBackInsteadOfFailing) {
  // Whatever an internal check finds, a query answers and says so: no exception, and the
  // answer is the visibility method's.
  const Scenario sc = scenario({{5, 0}, {0, 5}, {3, -4}}, {5, 5, 5}, {10, 0}, {0, 10});
  const GlobalNetwork net(sc);
  const PlanResult r = net.query(sc.start, sc.goal);
  const PlanResult v = visibility::VisibilityPlanner().plan(sc);
  ASSERT_TRUE(v.feasible());
  EXPECT_TRUE(r.feasible());
  EXPECT_NEAR(r.length, v.length, 1e-9 * v.length);
}

}  // namespace
}  // namespace cellfly::core::global
