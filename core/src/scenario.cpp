#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

std::vector<Disk> Scenario::disks() const {
  std::vector<Disk> out;
  out.reserve(stations.size());
  for (const Station& s : stations) out.push_back(s.disk());
  return out;
}

Scenario make_scenario(const std::vector<Vec2>& positions, double radius, Vec2 start, Vec2 goal) {
  Scenario sc;
  sc.stations.reserve(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    sc.stations.push_back({"g" + std::to_string(i), positions[i], radius});
  }
  sc.start = start;
  sc.goal = goal;
  return sc;
}

}  // namespace cellfly::core
