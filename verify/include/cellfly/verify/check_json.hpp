#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cellfly/core/scenario.hpp"
#include "cellfly/verify/check_trajectory.hpp"

namespace cellfly::verify {

/// The `cellfly check` JSON (docs/cli.md, "check"): scenario, trajectory (the name it was read
/// from), feasible, length, length_bounds, first_uncovered, uncovered, legs and handovers (stations
/// by id), optimum, optimum_status, gap, sequence_optimum, duration_s, max_speed, warnings,
/// wall_time_s.
nlohmann::json check_to_json(const TrajectoryCheck& check, const core::Scenario& scenario,
                             const std::string& trajectory);

}  // namespace cellfly::verify
