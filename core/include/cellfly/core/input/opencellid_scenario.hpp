#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cellfly/core/input/opencellid.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// How the stations of an imported network get their coverage radius. OpenCelliD's `range` is
/// the extent of the measurements a cell was seen in, not its coverage: it becomes the radius
/// only when asked (range_as_radius).
struct ImportCoverage {
  /// The scenario's "link" object (docs/cli.md "Scenario files"), e.g. {"model": "uma-av"}:
  /// every station gets this budget's radius. Used when neither `radius` nor range_as_radius.
  nlohmann::json link = nlohmann::json::object();
  std::optional<double> radius;  ///< one radius for every station, m
  bool range_as_radius = false;  ///< each station's radius is the largest `range` of its cells
};

/// The start and goal written into the scenario, [lon, lat]; each defaults to the first
/// station's position (a covered point), for `cellfly plan --start .. --goal ..` to replace.
struct ImportMission {
  std::optional<Vec2> start;
  std::optional<Vec2> goal;
};

/// The imported network as a lon/lat scenario (projected as the loader projects one), the same
/// that loading cell_network_json's text gives. `source` names the file in errors. Throws
/// ScenarioError when no station is left, more than kMaxStations are, the link or radius is
/// invalid, or a point is beyond the projection's reach (docs/geodetic.md).
Scenario cell_network_scenario(const CellNetwork& network, const ImportCoverage& coverage, const ImportMission& mission,
                               const std::string& name, const std::string& source);

/// The scenario file of cell_network_scenario: "coordinates": "lonlat", "link" (or "radius",
/// or per-station radii), stations {"id", "x": lon, "y": lat}, start and goal. Positions are
/// written as read (shortest round-trip decimal), so loading the file gives the same scenario.
std::string cell_network_json(const CellNetwork& network, const ImportCoverage& coverage, const ImportMission& mission,
                              const std::string& name, const std::string& description);

}  // namespace cellfly::core
