#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::cli {

/// --geojson FILE (the paths, handovers, start and goal as a GeoJSON FeatureCollection) and
/// --geojson-disks (the coverage disks too).
struct GeoJsonOutput {
  std::string file;
  bool disks = false;
  void add_to(CLI::App& cmd);
  [[nodiscard]] bool on_stdout() const { return file == "-"; }
  /// Throws UsageError when both this and the JSON output (`json_target`) are stdout.
  void check_stdout(const std::string& json_target) const;
  /// Writes the file when one was asked for.
  void write(const core::Scenario& scenario, const std::vector<const core::PlanResult*>& plans) const;
};

}  // namespace cellfly::cli
