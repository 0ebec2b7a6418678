#pragma once

#include <cstddef>
#include <vector>

#include "cellfly/core/energy_params.hpp"

namespace cellfly::core {

/// Flying a path of length D at constant speed V: T = D / V, E = P(V) D / V.
struct TimeEnergyPoint {
  double speed = 0.0;   ///< m/s
  double time = 0.0;    ///< s
  double energy = 0.0;  ///< J
};
TimeEnergyPoint time_energy_at(const EnergyParams& params, double distance, double speed);

struct TimeEnergyTradeoff {
  double distance = 0.0;          ///< D, m
  double max_speed = 0.0;         ///< Vmax, m/s
  double min_power_speed = 0.0;   ///< V_mp
  double min_power = 0.0;         ///< P(V_mp), W
  double min_energy_speed = 0.0;  ///< V_mr (clamped to Vmax)
  TimeEnergyPoint min_time;       ///< (Tmin, E_Tmin), at Vmax
  TimeEnergyPoint min_energy;     ///< (T_Emin, Emin), at V_mr
  /// The Pareto boundary from min_time to min_energy: speed decreasing from Vmax to V_mr,
  /// time increasing, energy decreasing. Speeds are evenly spaced in 1/V (so in time).
  std::vector<TimeEnergyPoint> boundary;
};

/// The time-energy trade-off of a path of length D >= 0 flown at one constant speed in
/// [V_mr, Vmax]: slower than V_mr costs both more time and more energy, so the Pareto
/// boundary is that speed interval. Throws std::invalid_argument for D < 0, Vmax <= 0 or
/// fewer than 2 samples.
TimeEnergyTradeoff time_energy_tradeoff(const EnergyParams& params, double distance, double max_speed,
                                        std::size_t samples = 101);

}  // namespace cellfly::core
