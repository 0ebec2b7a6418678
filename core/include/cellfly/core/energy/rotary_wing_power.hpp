#pragma once

#include "cellfly/core/energy_params.hpp"

namespace cellfly::core {

/// Propulsion power of a rotary-wing UAV in level flight at speed V >= 0 (docs/math.md section 7 "Energy"):
///   P(V) = P0 (1 + 3 V^2 / U_tip^2) + Pi (sqrt(1 + V^4 / (4 v0^4)) - V^2 / (2 v0^2))^(1/2)
///          + 0.5 d0 rho s A V^3,   in W.
/// The induced term is evaluated in a cancellation-free form. Throws std::invalid_argument
/// for V < 0.
double propulsion_power(const EnergyParams& params, double speed);

/// dP/dV, W / (m/s).
double propulsion_power_derivative(const EnergyParams& params, double speed);

/// Energy per metre flown at constant speed V > 0: P(V) / V, J/m.
double energy_per_metre(const EnergyParams& params, double speed);

/// The speed in [0, max_speed] of least power (the maximum-endurance speed).
double minimum_power_speed(const EnergyParams& params, double max_speed);

/// The speed in (0, max_speed] of least energy per metre (the maximum-range speed V_mr):
/// where the tangent from the origin touches P(V).
double minimum_energy_speed(const EnergyParams& params, double max_speed);

}  // namespace cellfly::core
