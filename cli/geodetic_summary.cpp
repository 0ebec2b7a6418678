#include "geodetic_summary.hpp"

#include <iomanip>
#include <sstream>

#include "cellfly/core/geodetic/geodesic.hpp"
#include "cellfly/core/geodetic/lonlat_scenario.hpp"
#include "cellfly/core/scenario_error.hpp"

namespace cellfly::cli {

std::string geodetic_summary(const core::Scenario& sc, const std::vector<core::Vec2>& path) {
  if (!sc.projection || path.size() < 2) return "";
  std::vector<core::Vec2> lonlat;
  for (const core::Vec2& p : path) lonlat.push_back(sc.projection->to_lonlat(p));
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << "geodesic length: " << core::geodesic_length(lonlat)
     << " m on the WGS84 ellipsoid   planned in: " << sc.projection->definition() << '\n';
  return os.str();
}

std::vector<core::Vec2> waypoints_in_metres(const core::Scenario& sc, const std::vector<core::Vec2>& lonlat,
                                            const std::string& file) {
  if (!sc.projection) return lonlat;
  std::vector<core::Vec2> out;
  out.reserve(lonlat.size());
  try {
    for (std::size_t i = 0; i < lonlat.size(); ++i) {
      out.push_back(core::checked_to_metres(*sc.projection, lonlat[i], "waypoints[" + std::to_string(i) + "]"));
    }
  } catch (const core::ScenarioError& e) {
    throw core::ScenarioError(file + ": " + e.what());
  }
  return out;
}

}  // namespace cellfly::cli
