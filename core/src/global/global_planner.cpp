#include "cellfly/core/global/global_planner.hpp"

#include <chrono>

#include "cellfly/core/global/global_network.hpp"

namespace cellfly::core::global {

PlanResult GlobalPlanner::plan(const Scenario& scenario) {
  const auto t0 = std::chrono::steady_clock::now();
  const GlobalNetwork network(scenario);
  PlanResult result = network.query(scenario.start, scenario.goal);
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace cellfly::core::global
