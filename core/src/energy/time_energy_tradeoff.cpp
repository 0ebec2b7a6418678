#include "cellfly/core/energy/time_energy_tradeoff.hpp"

#include <stdexcept>

#include "cellfly/core/energy/rotary_wing_power.hpp"

namespace cellfly::core {

TimeEnergyPoint time_energy_at(const EnergyParams& p, double distance, double speed) {
  return {speed, distance / speed, propulsion_power(p, speed) * distance / speed};
}

TimeEnergyTradeoff time_energy_tradeoff(const EnergyParams& p, double distance, double max_speed, std::size_t samples) {
  if (!(distance >= 0.0)) throw std::invalid_argument("time-energy trade-off: the distance must be non-negative");
  if (!(max_speed > 0.0)) throw std::invalid_argument("time-energy trade-off: the maximum speed must be positive");
  if (samples < 2) throw std::invalid_argument("time-energy trade-off: at least 2 boundary samples");
  TimeEnergyTradeoff t;
  t.distance = distance;
  t.max_speed = max_speed;
  t.min_power_speed = minimum_power_speed(p, max_speed);
  t.min_power = propulsion_power(p, t.min_power_speed);
  t.min_energy_speed = minimum_energy_speed(p, max_speed);
  t.min_time = time_energy_at(p, distance, max_speed);
  t.min_energy = time_energy_at(p, distance, t.min_energy_speed);
  const double s_fast = 1.0 / max_speed;
  const double s_slow = 1.0 / t.min_energy_speed;
  t.boundary.reserve(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(samples - 1);
    const double v = k == 0             ? max_speed
                     : k + 1 == samples ? t.min_energy_speed
                                        : 1.0 / (s_fast + f * (s_slow - s_fast));
    t.boundary.push_back(time_energy_at(p, distance, v));
  }
  return t;
}

}  // namespace cellfly::core
