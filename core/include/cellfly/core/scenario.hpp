#pragma once

#include <string>
#include <vector>

#include "cellfly/core/energy_params.hpp"
#include "cellfly/core/outage_limits.hpp"
#include "cellfly/geometry/disk.hpp"

namespace cellfly::core {

using geometry::Disk;
using geometry::Vec2;

/// A ground base station and its coverage radius at the UAV's altitude.
struct Station {
  std::string id;
  Vec2 position{0.0, 0.0};
  double radius = 0.0;

  [[nodiscard]] Disk disk() const { return {position, radius}; }
};

struct UavParams {
  double speed = 30.0;      ///< cruise speed used for the reported mission time, m/s
  double max_speed = 70.0;  ///< Vmax, m/s
  EnergyParams energy;      ///< rotary-wing propulsion model (docs/math.md section 7 "Energy")
};

/// One start -> goal pair on a network.
struct Query {
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
};

/// One planning instance: stations, take-off and landing points, UAV parameters.
struct Scenario {
  std::string name;
  std::vector<Station> stations;
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  UavParams uav;
  /// Further start -> goal pairs on the same network (the file's optional "queries"), for
  /// Planner::plan_queries; plan() answers start -> goal only.
  std::vector<Query> queries;
  /// Tolerated outage (the file's optional "outage"), for the `outage` method.
  OutageLimits outage;

  [[nodiscard]] std::vector<Disk> disks() const;
  [[nodiscard]] Disk disk(std::size_t i) const { return stations[i].disk(); }
};

/// A scenario with equal radii R for every station, ids "g0", "g1", ...
Scenario make_scenario(const std::vector<Vec2>& positions, double radius, Vec2 start, Vec2 goal);

}  // namespace cellfly::core
