#pragma once

#include <random>
#include <string>

#include "cellfly/core/scenario.hpp"

namespace cellfly::testing {

/// A small random map for the outage tests: `stations` disks of radius 0.7 to 1.3 with centres
/// in [0, 6]^2, from the first station's centre to the last one's, at 2 m/s (1 s of outage is
/// 2 m), so that some pairs overlap and some leave gaps.
inline core::Scenario random_outage_map(std::mt19937& rng, int stations) {
  std::uniform_real_distribution<double> x(0.0, 6.0);
  std::uniform_real_distribution<double> r(0.7, 1.3);
  core::Scenario sc;
  for (int i = 0; i < stations; ++i) sc.stations.push_back({"g" + std::to_string(i), {x(rng), x(rng)}, r(rng)});
  sc.start = sc.stations.front().position;
  sc.goal = sc.stations.back().position;
  sc.uav.speed = 2.0;
  return sc;
}

}  // namespace cellfly::testing
