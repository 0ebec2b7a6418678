#pragma once

#include <string>
#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

struct PlanDrawing {
  const PlanResult* plan = nullptr;
  std::string label;   ///< legend text; empty: the method's name and length
  std::string colour;  ///< SVG colour; empty: from a fixed palette
};

/// The scenario as a map: coverage disks, stations (labelled by id), start and goal, each
/// trajectory with its handover points marked by kind (filled = turning, hollow =
/// non-turning) and labelled "from→to" by station ids (up to 200 handovers in all), a legend
/// and a scale bar. North up. `highlights` are polylines drawn wide in a
/// warning colour under the trajectories (e.g. a path's uncovered stretches).
std::string plan_svg(const Scenario& scenario, const std::vector<PlanDrawing>& plans, const std::string& title = "",
                     const std::vector<std::vector<Vec2>>& highlights = {});

}  // namespace cellfly::core
