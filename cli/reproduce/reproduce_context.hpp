#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::cli::reproduce {

/// Everything a figure needs: where to write, the map of the single-map figures and the seeds.
struct Context {
  std::filesystem::path out;
  core::Scenario scenario;  ///< --scenario FILE, or the bundled examples/scenarios/default.json
  std::string map_name;     ///< the scenario's name (its file name when it has none), for titles
  std::uint64_t seed = 2026;
  bool quick = false;  ///< fewer random instances (tests)
};

/// One figure's files and a few lines of Markdown saying what it shows, with its numbers.
struct FigureOutput {
  std::vector<std::string> files;
  std::string summary;
};

struct TimedPlan {
  core::PlanResult result;
  double seconds = 0.0;
};

/// Plans with a method by name (Q for method2), timed with a steady clock.
TimedPlan timed_plan(const std::string& method, const core::Scenario& scenario, int quantisation = 8);
/// "global" when the registry has it, else "visibility" (both exact).
std::string exact_method();
/// Methods compared in Fig. 12, Table 3 and the runtime chart (method2 at Q = 8).
std::vector<std::string> compared_methods();
/// Writes a file under the output folder and returns its name.
std::string save(const Context& ctx, const std::string& name, const std::string& text);
std::string fixed(double value, int decimals);

/// The seeded random instances shared by Fig. 11 and the gap distribution: the paper method
/// and the exact optimum on each.
struct InstanceRun {
  std::uint64_t seed = 0;
  std::size_t stations = 0;
  core::PlanResult paper;
  core::PlanResult exact;
};
std::vector<InstanceRun> run_instances(const Context& ctx);

FigureOutput sequences_figure(const Context& ctx);                                         // Fig. 7-8
FigureOutput quantisation_figures(const Context& ctx);                                     // Fig. 9-10
FigureOutput iterations_figure(const Context& ctx, const std::vector<InstanceRun>& runs);  // Fig. 11
FigureOutput all_methods_figure(const Context& ctx);                                       // Fig. 12, Table 3
FigureOutput tradeoff_figure(const Context& ctx);                                          // Fig. 13
FigureOutput gap_figure(const Context& ctx, const std::vector<InstanceRun>& runs);
FigureOutput runtime_figure(const Context& ctx);
FigureOutput outage_figure(const Context& ctx);  // mission time vs T_max (docs/outage.md)

}  // namespace cellfly::cli::reproduce
