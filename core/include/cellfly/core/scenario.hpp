#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cellfly/core/energy_params.hpp"
#include "cellfly/core/geodetic/geodetic_projection.hpp"
#include "cellfly/core/link_budget.hpp"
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
  /// Index into Scenario::links of the budget this radius comes from; -1 when the file gave
  /// the radius itself (then the SNR along a path is unknown).
  int link = -1;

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
  /// Set for a lon/lat scenario ("coordinates": "lonlat"): every point above is in its metres,
  /// and outputs map them back to [lon, lat].
  std::optional<GeodeticProjection> projection;
  /// The distinct resolved link budgets of the stations (the scenario's "link", then each
  /// station's own where it differs); Station::link indexes them.
  std::vector<LinkBudget> links;

  /// The budget behind station i's radius, or nullptr when the radius was given directly.
  [[nodiscard]] const LinkBudget* link_of(std::size_t i) const {
    const int k = stations[i].link;
    return k < 0 ? nullptr : &links[static_cast<std::size_t>(k)];
  }
  /// Tolerated outage (the file's optional "outage"), for the `outage` method.
  OutageLimits outage;

  [[nodiscard]] std::vector<Disk> disks() const;
  [[nodiscard]] Disk disk(std::size_t i) const { return stations[i].disk(); }
};

/// A scenario with equal radii R for every station, ids "g0", "g1", ...
Scenario make_scenario(const std::vector<Vec2>& positions, double radius, Vec2 start, Vec2 goal);

}  // namespace cellfly::core
