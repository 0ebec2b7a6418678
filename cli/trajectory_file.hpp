#pragma once

#include <string>
#include <vector>

#include "cellfly/core/input/input_warnings.hpp"
#include "cellfly/core/scenario.hpp"
#include "cellfly/verify/check_trajectory.hpp"

namespace cellfly::cli {

/// A trajectory file read for `cellfly check`.
struct TrajectoryFile {
  verify::Trajectory trajectory;
};

/// Reads a trajectory: JSON {"waypoints": [[x, y], ...], "sequence": [station ids], "times": [s]}
/// ("sequence" and "times" optional), or CSV with a header line naming the columns x,y[,t]
/// (chosen by the first non-blank character: '{' or '[' is JSON). Station ids are resolved
/// against the scenario. Throws core::ScenarioError "<file>: <what>" on bad input; unknown keys
/// and columns go to `warnings` (errors when it is strict).
TrajectoryFile load_trajectory(const std::string& path, const core::Scenario& scenario, core::InputWarnings& warnings);

}  // namespace cellfly::cli
