#pragma once

namespace cellfly::core {

/// Rotary-wing propulsion power parameters (Zeng, Xu, Zhang 2019; docs/math.md section 7 "Energy").
struct EnergyParams {
  double blade_profile_power = 79.8563;  ///< P0, W
  double induced_power = 88.6279;        ///< Pi, W
  double tip_speed = 120.0;              ///< U_tip, m/s
  double mean_induced_velocity = 4.03;   ///< v0, m/s
  double fuselage_drag_ratio = 0.6;      ///< d0
  double air_density = 1.225;            ///< rho, kg/m^3
  double rotor_solidity = 0.05;          ///< s
  double rotor_disc_area = 0.503;        ///< A, m^2
};

}  // namespace cellfly::core
