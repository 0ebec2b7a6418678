#include "cellfly/core/generators/query_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "cellfly/core/generators/instance_generator.hpp"

namespace cellfly::core {
namespace {

Scenario network(Layout layout, std::size_t stations, std::uint64_t seed) {
  LayoutOptions o;
  o.layout = layout;
  o.stations = stations;
  o.radius = 500.0;
  o.isd = 900.0;
  o.width = o.height = std::sqrt(static_cast<double>(stations) * 0.5e6);
  return generate_instance(o, seed);
}

bool covered(const Scenario& sc, const Vec2& p) {
  for (const Station& s : sc.stations) {
    if ((p - s.position).norm() <= s.radius * (1.0 + 1e-12)) return true;
  }
  return false;
}

double diagonal(const Scenario& sc) {
  Vec2 lo = sc.stations.front().position;
  Vec2 hi = lo;
  for (const Station& s : sc.stations) {
    lo = lo.cwiseMin(s.position);
    hi = hi.cwiseMax(s.position);
  }
  return (hi - lo).norm();
}

TEST(CrossingQueries, CoveredSeededAndFarApart) {
  for (Layout layout : {Layout::Uniform, Layout::Hex}) {
    const Scenario sc = network(layout, 400, 3);
    const auto pairs = crossing_queries(sc, 200, 11);
    ASSERT_EQ(pairs.size(), 200U);
    double mean = 0.0;
    for (const Query& q : pairs) {
      EXPECT_TRUE(covered(sc, q.start));
      EXPECT_TRUE(covered(sc, q.goal));
      mean += (q.goal - q.start).norm() / 200.0;
    }
    // Two independent uniform points of a square are 0.369 diagonals apart on average; the
    // goal is the farthest of up to 65 draws, so crossings are much longer.
    EXPECT_GT(mean, 0.5 * diagonal(sc)) << to_string(layout);
    const auto again = crossing_queries(sc, 200, 11);
    const auto other = crossing_queries(sc, 200, 12);
    bool differs = false;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      EXPECT_EQ(pairs[i].start, again[i].start);
      EXPECT_EQ(pairs[i].goal, again[i].goal);
      differs = differs || pairs[i].start != other[i].start;
    }
    EXPECT_TRUE(differs);
  }
}

TEST(MissionQueries, GoalStationInTheBand) {
  const Scenario sc = network(Layout::Hex, 900, 5);
  const double near = 5000.0;
  const double far = 9000.0;
  const auto pairs = mission_queries(sc, 100, near, far, 21);
  ASSERT_EQ(pairs.size(), 100U);
  for (const Query& q : pairs) {
    EXPECT_TRUE(covered(sc, q.start));
    // Some station centre lies in the band around the start and its disk holds the goal.
    bool explained = false;
    for (const Station& s : sc.stations) {
      const double d = (s.position - q.start).norm();
      explained = explained || (d >= near && d <= far && (q.goal - s.position).norm() <= s.radius * (1.0 + 1e-12));
    }
    EXPECT_TRUE(explained);
    EXPECT_GE((q.goal - q.start).norm(), near - 500.0);
    EXPECT_LE((q.goal - q.start).norm(), far + 500.0);
  }
  const auto again = mission_queries(sc, 100, near, far, 21);
  for (std::size_t i = 0; i < pairs.size(); ++i) EXPECT_EQ(pairs[i].goal, again[i].goal);
}

TEST(MissionQueries, RejectsABandThatIsEmptyOrDoesNotFit) {
  const Scenario sc = network(Layout::Uniform, 50, 1);
  EXPECT_THROW((void)mission_queries(sc, 3, 900.0, 100.0, 1), std::invalid_argument);
  EXPECT_THROW((void)mission_queries(sc, 3, -1.0, 100.0, 1), std::invalid_argument);
  EXPECT_THROW((void)mission_queries(sc, 3, std::nan(""), 100.0, 1), std::invalid_argument);
  EXPECT_THROW((void)mission_queries(sc, 3, 0.0, std::numeric_limits<double>::infinity(), 1), std::invalid_argument);
  // The network spans about 5 km: no station is 1,000 km from anywhere in it.
  EXPECT_THROW((void)mission_queries(sc, 3, 1e6, 2e6, 1), std::invalid_argument);
  EXPECT_THROW((void)crossing_queries(Scenario{}, 3, 1), std::invalid_argument);
}

}  // namespace
}  // namespace cellfly::core
