#include <gtest/gtest.h>

#include <stdexcept>

#include "cellfly/core/io/timeseries_csv.hpp"
#include "cellfly/core/path_result.hpp"
#include "cellfly/core/path_samples.hpp"

namespace cellfly::core {
namespace {

// Two radius-1 disks at (0, 0) and (1.5, 0), a bent path (0, 0) -> (0.75, 0.5) -> (1.5, 0)
// (the handover point is in both disks, 0.901388 m from each centre) served by station 0, then 1;
// both legs are sqrt(0.8125) = 0.901388 m long.
PlanResult bent_plan(const Scenario& sc) {
  PlanResult plan;
  fill_path(plan, sc, {0, 1}, {{0, 0}, {0.75, 0.5}, {1.5, 0}});
  return plan;
}

TEST(PathSamples, InterpolatesAlongTheLegsAndEndsAtTheGoal) {
  const Scenario sc = make_scenario({{0, 0}, {1.5, 0}}, 1.0, {0, 0}, {1.5, 0});
  const std::vector<PathSample> s = sample_path(sc, bent_plan(sc), 1.0, 0.5);
  // Length 1.802776 m at 1 m/s: samples at 0, 0.5, 1, 1.5 s and the goal at 1.802776 s.
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].t, 0.0);
  EXPECT_EQ(s[0].station, 0);
  // t = 0.5 s: 0.5 / 0.901388 = 0.554700 of the first leg: (0.416025, 0.277350), 0.5 m from station 0.
  EXPECT_NEAR(s[1].point.x(), 0.416025, 1e-6);
  EXPECT_NEAR(s[1].point.y(), 0.277350, 1e-6);
  EXPECT_EQ(s[1].station, 0);
  EXPECT_NEAR(s[1].distance, 0.5, 1e-12);
  // t = 1.5 s: 1.5 - 0.901388 = 0.598612 m along the second leg, 0.664101 of it:
  // (0.75 + 0.75 * 0.664101, 0.5 - 0.5 * 0.664101) = (1.248075, 0.167950), served by station 1
  // at 0.901388 - 0.598612 = 0.302776 m.
  EXPECT_EQ(s[3].station, 1);
  EXPECT_NEAR(s[3].point.x(), 1.248075, 1e-6);
  EXPECT_NEAR(s[3].point.y(), 0.167950, 1e-6);
  EXPECT_NEAR(s[3].distance, 0.302776, 1e-6);
  EXPECT_NEAR(s[4].t, 1.802776, 1e-6);
  EXPECT_EQ(s[4].point, Vec2(1.5, 0.0));
  EXPECT_EQ(s[4].station, 1);
  EXPECT_EQ(s[4].distance, 0.0);
}

TEST(PathSamples, AHandoverPointBelongsToTheStationItHandsOverTo) {
  const Scenario sc = make_scenario({{0, 0}, {1.5, 0}}, 1.0, {0, 0}, {1.5, 0});
  PlanResult plan;
  fill_path(plan, sc, {0, 1}, {{0, 0}, {1, 0}, {1.5, 0}});
  const std::vector<PathSample> s = sample_path(sc, plan, 1.0, 1.0);  // t = 0, 1 (the handover), 1.5
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[1].point, Vec2(1.0, 0.0));
  EXPECT_EQ(s[1].station, 1);
  EXPECT_EQ(s[1].distance, 0.5);
}

TEST(PathSamples, ASampleOnTheGoalIsNotRepeated) {
  const Scenario sc = make_scenario({{0, 0}}, 5.0, {0, 0}, {2, 0});
  PlanResult plan;
  fill_path(plan, sc, {0}, {{0, 0}, {2, 0}});
  EXPECT_EQ(sample_path(sc, plan, 1.0, 1.0).size(), 3u);  // t = 0, 1, and the goal at 2
  EXPECT_EQ(sample_path(sc, plan, 1.0, 5.0).size(), 2u);  // t = 0 and the goal
}

TEST(PathSamples, RejectsABadStepAndAnInfeasiblePlan) {
  const Scenario sc = make_scenario({{0, 0}}, 5.0, {0, 0}, {2, 0});
  PlanResult plan;
  fill_path(plan, sc, {0}, {{0, 0}, {2, 0}});
  EXPECT_THROW((void)sample_path(sc, plan, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)sample_path(sc, plan, 1.0, 1e-9), std::invalid_argument);  // 2e9 samples
  EXPECT_THROW((void)sample_path(sc, infeasible_result(PlanStatus::Disconnected, "x"), 1.0, 1.0),
               std::invalid_argument);
}

TEST(TimeseriesCsv, SnrFromTheStationsBudgetAndLonLatFromTheHook) {
  Scenario sc = make_scenario({{0, 0}}, 501.0, {0, 0}, {300, 400});
  sc.links.push_back(LinkBudget{});
  sc.stations[0].link = 0;
  const std::vector<PathSample> s{{0.0, {300, 400}, 0, 500.0}};
  // snr = 80 - 10 log10(500^2 + 77.5^2) = 80 - 10 log10(256006.25) = 80 - 54.082506 = 25.917494 dB.
  const std::string csv = timeseries_csv(sc, s, [](const Vec2& p) {
    return std::array<double, 2>{p.x() / 10, p.y() / 10};
  });
  EXPECT_EQ(csv,
            "t,x,y,lon,lat,serving_station,distance_m,snr_db,margin_db\n"
            "0,300,400,30,40,g0,500,25.9174943192,0.0174943192495\n");
  sc.stations[0].link = -1;
  EXPECT_EQ(timeseries_csv(sc, s), "t,x,y,lon,lat,serving_station,distance_m,snr_db,margin_db\n0,300,400,,,g0,500,,\n");
}

}  // namespace
}  // namespace cellfly::core
