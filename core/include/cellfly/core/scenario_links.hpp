#pragma once

#include <string>

#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// Sets the SNR margin of every link budget of the scenario to `margin_db` (>= 0) and gives
/// each station the radius its budget then has (docs/math.md section 1: the path keeps
/// snr >= s_min + margin). Throws ScenarioError, naming `source`, when a station's radius was
/// given directly (no budget to shrink) or a budget no longer covers anything.
void set_link_margin(Scenario& scenario, double margin_db, const std::string& source);

/// The smallest and largest radius of the scenario's stations.
struct RadiusRange {
  double smallest = 0.0;
  double largest = 0.0;
};
[[nodiscard]] RadiusRange radius_range(const Scenario& scenario);
/// "radius 500.0 m", or "radii 350.5-711.9 m" when they differ (one decimal), for summaries.
[[nodiscard]] std::string radius_text(const Scenario& scenario);

}  // namespace cellfly::core
