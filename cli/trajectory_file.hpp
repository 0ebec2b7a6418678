#pragma once

#include <string>
#include <vector>

#include "cellfly/core/scenario.hpp"
#include "cellfly/verify/check_trajectory.hpp"

namespace cellfly::cli {

/// A trajectory file read for `cellfly check`, with the loader's warnings (unknown keys).
struct TrajectoryFile {
  verify::Trajectory trajectory;
  std::vector<std::string> warnings;
};

/// Reads a trajectory: JSON {"waypoints": [[x, y], ...], "sequence": [station ids], "times": [s]}
/// ("sequence" and "times" optional), or CSV with a header line naming the columns x,y[,t]
/// (chosen by the first non-blank character: '{' or '[' is JSON). Station ids are resolved
/// against the scenario. Throws core::ScenarioError "<file>: <what>" on bad input.
TrajectoryFile load_trajectory(const std::string& path, const core::Scenario& scenario);

}  // namespace cellfly::cli
