#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cellfly/core/input/opencellid.hpp"
#include "cellfly/core/input/opencellid_scenario.hpp"

namespace cellfly::cli {

/// How an OpenCelliD export becomes a network, shared by `import opencellid` and
/// `plan --opencellid`: the filters (--radio, --mcc, --net, --bbox), the merging of co-located
/// cells (--merge-distance) and the coverage (--link with --altitude, --carrier-ghz,
/// --coverage-probability; or --radius; or --range-as-radius).
class OpenCellidOptionSet {
 public:
  void add_to(CLI::App& cmd, const std::string& group);
  /// The reader's options; `strict`: malformed rows are errors. Throws UsageError for a bad value.
  [[nodiscard]] core::OpenCellidOptions reader(bool strict) const;
  [[nodiscard]] core::ImportCoverage coverage() const;

 private:
  std::vector<std::string> radios_;
  std::vector<std::string> mcc_;
  std::vector<std::string> net_;
  std::vector<double> bbox_;
  double merge_distance_ = core::OpenCellidOptions{}.merge_distance_m;
  std::string link_ = "free-space";
  std::optional<double> altitude_;
  std::optional<double> carrier_ghz_;
  std::optional<double> coverage_probability_;
  std::optional<double> radius_;
  bool range_as_radius_ = false;
};

/// The network read and made a scenario (planar metres of its projection); the report goes to
/// `report` (rows read, filtered, merged, malformed). Throws core::ScenarioError.
core::Scenario read_opencellid_scenario(const std::string& path, const OpenCellidOptionSet& options, bool strict,
                                        std::ostream& report);

}  // namespace cellfly::cli
