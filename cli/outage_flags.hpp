#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cellfly/core/scenario.hpp"
#include "cli_support.hpp"

namespace cellfly::cli {

/// --max-outage SECONDS and --total-outage SECONDS of `cellfly plan`: they override the
/// scenario's "outage" limits. Limits from either select --method outage when no method is
/// named; the paper method honours them too (its iteration with outage legs).
class OutageFlags {
 public:
  void add_to(CLI::App& cmd);
  /// Sets the limits given on the scenario and, when it then has limits and no --method was
  /// named, the method. UsageError for a value that is not a number >= 0, or for flags given
  /// with another method named.
  void apply(core::Scenario& scenario, PlanOptionSet& plan) const;
  /// Sets the limits given on the scenario only (`cellfly check`); true when any was given.
  bool apply_limits(core::Scenario& scenario) const;

 private:
  std::string max_text_;
  std::string total_text_;
  CLI::Option* max_ = nullptr;
  CLI::Option* total_ = nullptr;
  CLI::Option* method_ = nullptr;
};

/// For `cellfly check`: the outage report of a given path against the scenario's limits, as a
/// PlanResult that outage_summary and the plan JSON fields understand.
core::PlanResult outage_check(const core::Scenario& scenario, const std::vector<core::Vec2>& waypoints);

/// The outage lines of the text summary: each piece, and the limits met or not.
std::string outage_summary(const core::PlanResult& result);

}  // namespace cellfly::cli
