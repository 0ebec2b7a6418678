#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cellfly/core/scenario.hpp"

namespace cellfly::cli {

/// --start X,Y and --goal X,Y: another mission on the scenario's network, in the scenario's
/// coordinates (lon,lat for a lon/lat scenario).
struct MissionOverride {
  std::string start;
  std::string goal;
  void add_to(CLI::App& cmd);
  [[nodiscard]] bool given() const { return !start.empty() || !goal.empty(); }
  /// Replaces the scenario's start and goal by those given. Throws UsageError with one line
  /// for a value that is not two finite numbers or not a valid point of the scenario.
  void apply(core::Scenario& scenario) const;
};

}  // namespace cellfly::cli
