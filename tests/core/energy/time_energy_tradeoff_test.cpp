#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/core/energy/rotary_wing_power.hpp"
#include "cellfly/core/energy/time_energy_tradeoff.hpp"

namespace cellfly::core {
namespace {

TEST(TimeEnergyTradeoff, EndPointsAreVmaxAndTheMinimumEnergySpeed) {
  const EnergyParams p;
  const double d = 4000.0;
  const TimeEnergyTradeoff t = time_energy_tradeoff(p, d, 70.0, 51);
  EXPECT_EQ(t.min_time.speed, 70.0);
  EXPECT_DOUBLE_EQ(t.min_time.time, 4000.0 / 70.0);
  EXPECT_DOUBLE_EQ(t.min_time.energy, propulsion_power(p, 70.0) * 4000.0 / 70.0);
  EXPECT_EQ(t.min_energy.speed, minimum_energy_speed(p, 70.0));
  EXPECT_DOUBLE_EQ(t.min_energy.time, d / t.min_energy.speed);
  EXPECT_DOUBLE_EQ(t.min_energy.energy, energy_per_metre(p, t.min_energy.speed) * d);
  EXPECT_EQ(t.min_power_speed, minimum_power_speed(p, 70.0));
  EXPECT_DOUBLE_EQ(t.min_power, propulsion_power(p, t.min_power_speed));
  ASSERT_EQ(t.boundary.size(), 51u);
  EXPECT_EQ(t.boundary.front().speed, t.min_time.speed);
  EXPECT_EQ(t.boundary.back().speed, t.min_energy.speed);
}

TEST(TimeEnergyTradeoff, BoundaryTimeIncreasesWhileEnergyDecreases) {
  const TimeEnergyTradeoff t = time_energy_tradeoff(EnergyParams{}, 3500.0, 70.0, 200);
  for (std::size_t k = 1; k < t.boundary.size(); ++k) {
    EXPECT_LT(t.boundary[k].speed, t.boundary[k - 1].speed) << k;
    EXPECT_GT(t.boundary[k].time, t.boundary[k - 1].time) << k;
    EXPECT_LT(t.boundary[k].energy, t.boundary[k - 1].energy) << k;
  }
}

// Every boundary point is Pareto-optimal among constant speeds: no speed on a fine grid of
// (0, Vmax] is both at least as fast and at least as frugal, strictly in one.
TEST(TimeEnergyTradeoff, NoConstantSpeedDominatesABoundaryPoint) {
  const EnergyParams p;
  const TimeEnergyTradeoff t = time_energy_tradeoff(p, 1000.0, 70.0, 40);
  for (const TimeEnergyPoint& b : t.boundary) {
    for (double v = 0.05; v <= 70.0; v += 0.05) {
      const TimeEnergyPoint q = time_energy_at(p, 1000.0, v);
      const bool dominates = q.time <= b.time && q.energy <= b.energy && (q.time < b.time || q.energy < b.energy);
      EXPECT_FALSE(dominates && std::abs(q.speed - b.speed) > 1e-9) << "V = " << v << " dominates " << b.speed;
    }
  }
}

TEST(TimeEnergyTradeoff, SlowMaximumSpeedCollapsesTheBoundary) {
  const TimeEnergyTradeoff t = time_energy_tradeoff(EnergyParams{}, 1000.0, 15.0, 5);
  EXPECT_EQ(t.min_energy_speed, 15.0);
  for (const TimeEnergyPoint& b : t.boundary) EXPECT_EQ(b.speed, 15.0);
}

TEST(TimeEnergyTradeoff, ScalesWithTheDistance) {
  const TimeEnergyTradeoff a = time_energy_tradeoff(EnergyParams{}, 1000.0, 70.0, 11);
  const TimeEnergyTradeoff b = time_energy_tradeoff(EnergyParams{}, 3000.0, 70.0, 11);
  for (std::size_t k = 0; k < a.boundary.size(); ++k) {
    EXPECT_DOUBLE_EQ(b.boundary[k].speed, a.boundary[k].speed);
    EXPECT_NEAR(b.boundary[k].time, 3.0 * a.boundary[k].time, 1e-9);
    EXPECT_NEAR(b.boundary[k].energy, 3.0 * a.boundary[k].energy, 1e-6);
  }
}

TEST(TimeEnergyTradeoff, RejectsBadArguments) {
  EXPECT_THROW((void)time_energy_tradeoff(EnergyParams{}, -1.0, 70.0), std::invalid_argument);
  EXPECT_THROW((void)time_energy_tradeoff(EnergyParams{}, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)time_energy_tradeoff(EnergyParams{}, 1.0, 70.0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace cellfly::core
