#include "cellfly/core/energy/rotary_wing_power.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cellfly/core/energy/scalar_minimum.hpp"

namespace cellfly::core {

namespace {

// With a = V^2 / (2 v0^2) the induced factor is sqrt(1 + a^2) - a = 1 / (sqrt(1 + a^2) + a);
// the second form does not cancel at high speed.
struct Induced {
  double a;
  double root;  ///< sqrt(1 + a^2)
  double g;     ///< sqrt(1 + a^2) - a
};

Induced induced(const EnergyParams& p, double v) {
  const double v0sq = p.mean_induced_velocity * p.mean_induced_velocity;
  const double a = v * v / (2.0 * v0sq);
  const double root = std::sqrt(1.0 + a * a);
  return {a, root, 1.0 / (root + a)};
}

double parasite_coefficient(const EnergyParams& p) {
  return 0.5 * p.fuselage_drag_ratio * p.air_density * p.rotor_solidity * p.rotor_disc_area;
}

void check_speed(double v) {
  if (!(v >= 0.0)) throw std::invalid_argument("propulsion power: the speed must be non-negative");
}

}  // namespace

double propulsion_power(const EnergyParams& p, double v) {
  check_speed(v);
  const double ut2 = p.tip_speed * p.tip_speed;
  const Induced in = induced(p, v);
  return p.blade_profile_power * (1.0 + 3.0 * v * v / ut2) + p.induced_power * std::sqrt(in.g) +
         parasite_coefficient(p) * v * v * v;
}

double propulsion_power_derivative(const EnergyParams& p, double v) {
  check_speed(v);
  const double ut2 = p.tip_speed * p.tip_speed;
  const double v0sq = p.mean_induced_velocity * p.mean_induced_velocity;
  const Induced in = induced(p, v);
  // d/dV sqrt(g) = g'/(2 sqrt g), g' = (a/sqrt(1+a^2) - 1) da/dV = -(g / sqrt(1+a^2)) V / v0^2.
  const double d_induced = -p.induced_power * (v / v0sq) * std::sqrt(in.g) / (2.0 * in.root);
  return p.blade_profile_power * 6.0 * v / ut2 + d_induced + 3.0 * parasite_coefficient(p) * v * v;
}

double energy_per_metre(const EnergyParams& p, double v) {
  if (!(v > 0.0)) throw std::invalid_argument("energy per metre: the speed must be positive");
  return propulsion_power(p, v) / v;
}

double minimum_power_speed(const EnergyParams& p, double max_speed) {
  if (!(max_speed > 0.0)) throw std::invalid_argument("minimum power speed: the maximum speed must be positive");
  return minimise_smooth([&](double v) { return propulsion_power(p, v); },
                         [&](double v) { return propulsion_power_derivative(p, v); }, 0.0, max_speed)
      .x;
}

double minimum_energy_speed(const EnergyParams& p, double max_speed) {
  if (!(max_speed > 0.0)) throw std::invalid_argument("minimum energy speed: the maximum speed must be positive");
  // P(V)/V grows like P(0)/V near 0, so a small positive lower end loses nothing.
  const double lo = 1e-6 * max_speed;
  return minimise_smooth(
             [&](double v) { return energy_per_metre(p, v); },
             [&](double v) { return (propulsion_power_derivative(p, v) * v - propulsion_power(p, v)) / (v * v); }, lo,
             max_speed)
      .x;
}

}  // namespace cellfly::core
