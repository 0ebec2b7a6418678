#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/core/energy/rotary_wing_power.hpp"
#include "cellfly/core/scenario_json.hpp"

namespace cellfly::core {
namespace {

// The formula of docs/math.md section 7 "Energy" written out literally (no cancellation-free rewrite).
double literal_power(const EnergyParams& p, double v) {
  const double v0 = p.mean_induced_velocity;
  return p.blade_profile_power * (1.0 + 3.0 * v * v / (p.tip_speed * p.tip_speed)) +
         p.induced_power *
             std::sqrt(std::sqrt(1.0 + std::pow(v, 4) / (4.0 * std::pow(v0, 4))) - v * v / (2.0 * v0 * v0)) +
         0.5 * p.fuselage_drag_ratio * p.air_density * p.rotor_solidity * p.rotor_disc_area * v * v * v;
}

TEST(RotaryWingPower, HoverIsBladeProfilePlusInduced) {
  const EnergyParams p;
  EXPECT_NEAR(propulsion_power(p, 0.0), 79.8563 + 88.6279, 1e-12);
}

// V = 2 v0: a = V^2 / (2 v0^2) = 2, induced factor sqrt(sqrt(5) - 2) = 0.4858682717566457;
// blade term 79.8563 (1 + 3 * 8.06^2 / 120^2) = 80.937082; induced 88.6279 * 0.485868 =
// 43.061485; parasite 0.5 * 0.6 * 1.225 * 0.05 * 0.503 * 8.06^3 = 4.839500.
TEST(RotaryWingPower, ByHandAtTwiceTheInducedVelocity) {
  const EnergyParams p;
  const double expected = 79.8563 * (1.0 + 3.0 * 8.06 * 8.06 / 14400.0) + 88.6279 * 0.4858682717566457 +
                          0.5 * 0.6 * 1.225 * 0.05 * 0.503 * 8.06 * 8.06 * 8.06;
  EXPECT_NEAR(propulsion_power(p, 8.06), expected, 1e-9);
  EXPECT_NEAR(propulsion_power(p, 8.06), 80.937082 + 43.061485 + 4.839500, 1e-5);
}

TEST(RotaryWingPower, MatchesTheLiteralFormula) {
  const EnergyParams p;
  for (double v = 0.0; v <= 70.0; v += 0.7)
    EXPECT_NEAR(propulsion_power(p, v), literal_power(p, v), 1e-9 * literal_power(p, v));
}

TEST(RotaryWingPower, DerivativeMatchesCentralDifferences) {
  const EnergyParams p;
  for (double v = 0.5; v <= 69.5; v += 1.5) {
    const double h = 1e-5;
    const double fd = (propulsion_power(p, v + h) - propulsion_power(p, v - h)) / (2.0 * h);
    EXPECT_NEAR(propulsion_power_derivative(p, v), fd, 1e-6 * (1.0 + std::abs(fd))) << "V = " << v;
  }
  EXPECT_EQ(propulsion_power_derivative(p, 0.0), 0.0);
}

TEST(RotaryWingPower, RejectsNegativeSpeed) {
  EXPECT_THROW((void)propulsion_power(EnergyParams{}, -1.0), std::invalid_argument);
  EXPECT_THROW((void)energy_per_metre(EnergyParams{}, 0.0), std::invalid_argument);
}

// Argmin over a grid of step h: independent of the code under test.
template <class F>
double scan_argmin(F f, double lo, double hi, double h) {
  double best = lo;
  double best_value = f(lo);
  for (double v = lo; v <= hi; v += h) {
    if (f(v) < best_value) {
      best_value = f(v);
      best = v;
    }
  }
  return best;
}

TEST(OptimalSpeeds, MinimumPowerSpeedAgainstFineScan) {
  const EnergyParams p;
  const double v = minimum_power_speed(p, 70.0);
  const double scanned = scan_argmin([&](double x) { return literal_power(p, x); }, 0.0, 70.0, 1e-4);
  EXPECT_NEAR(v, scanned, 2e-4);
  EXPECT_NEAR(v, 10.2, 0.05);  // docs/math.md section 7 "Energy"
  EXPECT_LT(std::abs(propulsion_power_derivative(p, v)), 1e-9);
  EXPECT_LE(propulsion_power(p, v), propulsion_power(p, v - 1e-6));
  EXPECT_LE(propulsion_power(p, v), propulsion_power(p, v + 1e-6));
}

TEST(OptimalSpeeds, MinimumEnergySpeedAgainstFineScan) {
  const EnergyParams p;
  const double v = minimum_energy_speed(p, 70.0);
  const double scanned = scan_argmin([&](double x) { return literal_power(p, x) / x; }, 1e-3, 70.0, 1e-4);
  EXPECT_NEAR(v, scanned, 2e-4);
  EXPECT_NEAR(v, 18.3, 0.05);  // docs/math.md section 7 "Energy"
  // Tangent from the origin: P'(V) V = P(V).
  EXPECT_NEAR(propulsion_power_derivative(p, v) * v, propulsion_power(p, v), 1e-8);
  EXPECT_LE(energy_per_metre(p, v), energy_per_metre(p, v - 1e-6));
  EXPECT_LE(energy_per_metre(p, v), energy_per_metre(p, v + 1e-6));
}

TEST(OptimalSpeeds, ClampedToTheMaximumSpeed) {
  const EnergyParams p;
  EXPECT_DOUBLE_EQ(minimum_power_speed(p, 5.0), 5.0);
  EXPECT_DOUBLE_EQ(minimum_energy_speed(p, 12.0), 12.0);
  EXPECT_THROW((void)minimum_energy_speed(p, 0.0), std::invalid_argument);
}

// A lighter drag raises both optimal speeds (less parasite power at speed).
TEST(OptimalSpeeds, FollowTheParameters) {
  EnergyParams low_drag;
  low_drag.fuselage_drag_ratio = 0.3;
  EXPECT_GT(minimum_power_speed(low_drag, 70.0), minimum_power_speed(EnergyParams{}, 70.0));
  EXPECT_GT(minimum_energy_speed(low_drag, 70.0), minimum_energy_speed(EnergyParams{}, 70.0));
}

TEST(EnergyParamsJson, ScenarioOverridesReachTheModel) {
  const Scenario sc = parse_scenario(R"({"stations": [{"id": "a", "x": 0, "y": 0, "radius": 100}],
      "start": [0, 0], "goal": [10, 0], "uav": {"P0": 100, "Pi": 50, "U_tip": 200, "v0": 5,
      "d0": 0.5, "rho": 1.2, "s": 0.04, "A": 0.6}})",
                                     "test");
  const EnergyParams& e = sc.uav.energy;
  EXPECT_EQ(e.blade_profile_power, 100.0);
  EXPECT_EQ(e.induced_power, 50.0);
  EXPECT_EQ(e.tip_speed, 200.0);
  EXPECT_EQ(e.mean_induced_velocity, 5.0);
  EXPECT_EQ(e.fuselage_drag_ratio, 0.5);
  EXPECT_EQ(e.air_density, 1.2);
  EXPECT_EQ(e.rotor_solidity, 0.04);
  EXPECT_EQ(e.rotor_disc_area, 0.6);
  EXPECT_NEAR(propulsion_power(e, 0.0), 150.0, 1e-12);
}

}  // namespace
}  // namespace cellfly::core
