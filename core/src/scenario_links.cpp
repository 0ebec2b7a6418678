#include "cellfly/core/scenario_links.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/scenario_limits.hpp"

namespace cellfly::core {

void set_link_margin(Scenario& sc, double margin_db, const std::string& source) {
  auto fail = [&](const std::string& what) { throw ScenarioError(source + ": " + what); };
  std::ostringstream margin;
  margin << margin_db;
  if (!(margin_db >= 0.0 && margin_db <= kMaxDecibels))
    fail("the SNR margin must be in [0, 1000] dB, got " + margin.str());
  for (std::size_t i = 0; i < sc.stations.size(); ++i) {
    if (sc.stations[i].link < 0) {
      fail("an SNR margin of " + margin.str() + " dB needs a link budget, but " + sc.stations[i].id + " (stations[" +
           std::to_string(i) + "]) has its radius given directly");
    }
  }
  std::vector<double> radii(sc.links.size());
  for (std::size_t k = 0; k < sc.links.size(); ++k) {
    sc.links[k].margin_db = margin_db;
    const auto r = sc.links[k].coverage_radius();
    if (!r || *r < kMinRadius) {
      fail("with an SNR margin of " + margin.str() + " dB link budget " + std::to_string(k) +
           " gives no coverage at the UAV's altitude");
    }
    radii[k] = *r;
  }
  for (Station& s : sc.stations) s.radius = radii[static_cast<std::size_t>(s.link)];
}

RadiusRange radius_range(const Scenario& sc) {
  RadiusRange out;
  if (sc.stations.empty()) return out;
  out.smallest = out.largest = sc.stations.front().radius;
  for (const Station& s : sc.stations) {
    out.smallest = std::min(out.smallest, s.radius);
    out.largest = std::max(out.largest, s.radius);
  }
  return out;
}

std::string radius_text(const Scenario& sc) {
  const RadiusRange r = radius_range(sc);
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  if (r.smallest == r.largest) {
    os << "radius " << r.smallest << " m";
  } else {
    os << "radii " << r.smallest << "-" << r.largest << " m";
  }
  return os.str();
}

}  // namespace cellfly::core
