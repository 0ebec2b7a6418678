#pragma once

#include <nlohmann/json.hpp>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// [x, y]
nlohmann::json to_json(const Vec2& p);

/// The stations' resolved coverage radii, in station order (m).
nlohmann::json radii_to_json(const Scenario& scenario);

/// The plan as the CLI's JSON object: feasible, reason, length, time, sequence, waypoints,
/// handovers, iterations, sequences_evaluated, method, and the rest of the statistics.
nlohmann::json plan_to_json(const PlanResult& result, const Scenario& scenario);

}  // namespace cellfly::core
