#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "cellfly/core/input/input_warnings.hpp"
#include "cellfly/core/scenario.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/scenario_limits.hpp"

namespace cellfly::core {

/// Parses a scenario from JSON text; `source` names it in error messages.
/// Throws ScenarioError with one clear line on any bad input.
Scenario parse_scenario(std::string_view json_text, const std::string& source = "<scenario>");
/// The same, reporting unknown keys to `warnings` (errors under InputWarnings::Policy::Strict):
/// `unknown key "vmax" at uav.vmax (did you mean "max_speed"?)`. Without it they are dropped.
Scenario parse_scenario(std::string_view json_text, const std::string& source, InputWarnings& warnings);

/// Reads and parses a scenario file. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& path);
/// The same with another cap on the file's size than kMaxScenarioBytes (scenario_limits.hpp).
Scenario load_scenario(const std::filesystem::path& path, std::size_t max_bytes);
/// Reads a scenario file, reporting unknown keys to `warnings`.
Scenario load_scenario(const std::filesystem::path& path, InputWarnings& warnings,
                       std::size_t max_bytes = kMaxScenarioBytes);

/// Parses start -> goal pairs, `[{"start": [x, y], "goal": [x, y]}, ...]`; `source` names the
/// text in error messages. Throws ScenarioError with one clear line on any bad input.
std::vector<Query> parse_queries(std::string_view json_text, const std::string& source = "<queries>");
std::vector<Query> parse_queries(std::string_view json_text, const std::string& source, InputWarnings& warnings);

/// Reads and parses a queries file (at most kMaxScenarioBytes). Throws ScenarioError.
std::vector<Query> load_queries(const std::filesystem::path& path);
std::vector<Query> load_queries(const std::filesystem::path& path, InputWarnings& warnings);

/// The scenario as JSON text (object form of stations, per-station radii).
std::string scenario_to_json(const Scenario& scenario);

}  // namespace cellfly::core
