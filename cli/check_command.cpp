// cellfly check SCENARIO TRAJECTORY: is a given path inside the coverage, how long is it, and how
// far from the optimum (docs/cli.md, docs/verification.md).

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/verify/check_json.hpp"
#include "cellfly/verify/check_trajectory.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "trajectory_file.hpp"

namespace cellfly::cli {

namespace {

struct CheckArgs {
  std::string scenario;
  std::string trajectory;
  std::string json;
  std::string svg;
};

std::string summary(const verify::TrajectoryCheck& c, const core::Scenario& sc, std::size_t waypoints) {
  std::ostringstream os;
  os << std::setprecision(9);
  os << "scenario: " << (sc.name.empty() ? "-" : sc.name) << " (" << sc.stations.size() << " stations)   trajectory: "
     << waypoints << " waypoints\n";
  os << "feasible (exact): " << (c.feasible ? "yes" : "no") << "   length: " << c.length << " m (proved in ["
     << std::setprecision(17) << c.length_bounds[0] << ", " << c.length_bounds[1] << "])\n" << std::setprecision(9);
  if (!c.feasible) {
    os << "uncovered: " << c.uncovered.size() << " stretches, " << c.uncovered_length << " m (approximate); first leaves at ("
       << c.first_uncovered->x() << ", " << c.first_uncovered->y() << "); at most " << c.max_violation_m
       << " m from the coverage (proved)\n";
  }
  os << "min margin: " << c.min_margin_m << " m (approximate)   legs: " << c.legs.size() << "   handovers: " << c.handovers.size()
     << "\n";
  if (c.optimum) {
    os << "optimum (global): " << c.optimum->length << " m   gap: ";
    if (c.gap) {
      os << *c.gap << "\n";
    } else {
      os << "- (zero-length optimum)\n";
    }
    if (c.optimum->proved) {
      os << "optimum proved: no path in the coverage is shorter than " << std::setprecision(17) << *c.optimum->lower_bound
         << " m, its path is covered (exact) and at most " << c.optimum->upper_bound << " m long\n"
         << std::setprecision(9);
    } else if (c.optimum->lower_bound) {
      os << "optimum not proved: lower bound " << *c.optimum->lower_bound << " m over all sequences\n";
    } else {
      os << "optimum not proved: " << c.optimum->lower_bound_note << "\n";
    }
  } else {
    os << "optimum: none (" << c.optimum_status << ")\n";
  }
  if (c.sequence_optimum) {
    os << "optimum for the given sequence: " << c.sequence_optimum->length << " m (proved >= " << c.sequence_optimum->lower_bound
       << ")\n";
  }
  if (c.max_speed) os << "duration: " << *c.duration_s << " s   max speed: " << *c.max_speed << " m/s\n";
  os << "wall time: " << std::fixed << std::setprecision(3) << c.wall_time_s * 1e3 << " ms\n";
  return os.str();
}

void run_check(const CheckArgs& a) {
  const core::Scenario sc = core::load_scenario(a.scenario);
  const TrajectoryFile file = load_trajectory(a.trajectory, sc);
  for (const std::string& w : file.warnings) std::cerr << "cellfly: warning: " << w << '\n';
  const verify::PreparedNetwork network(sc);
  const verify::TrajectoryCheck c = verify::check_trajectory(network, sc, file.trajectory);
  for (const std::string& w : c.warnings) std::cerr << "cellfly: warning: " << a.trajectory << ": " << w << '\n';
  std::ostream& human = a.json == "-" ? std::cerr : std::cout;
  human << summary(c, sc, file.trajectory.waypoints.size());
  if (!a.svg.empty()) {
    core::PlanResult path;
    path.method = "trajectory";
    path.length = c.length;
    path.waypoints = file.trajectory.waypoints;
    for (const verify::HandoverPoint& h : c.handovers) path.handovers.push_back({h.point, h.from, h.to, core::HandoverKind::NonTurning});
    std::ostringstream label;
    label << std::fixed << std::setprecision(1) << "trajectory: " << c.length << " m";
    if (!c.feasible) label << ", " << c.uncovered_length << " m uncovered (magenta)";
    std::vector<core::PlanDrawing> drawings{{&path, label.str(), "#d62728"}};
    core::PlanResult optimum;
    if (c.optimum) {
      optimum.method = "global";
      optimum.length = c.optimum->length;
      optimum.waypoints = c.optimum->waypoints;
      drawings.push_back({&optimum, "", "#1f77b4"});
    }
    std::vector<std::vector<core::Vec2>> highlights;
    for (const verify::UncoveredStretch& s : c.uncovered) highlights.push_back(s.points);
    write_text(a.svg, core::plan_svg(sc, drawings, sc.name, highlights));
  }
  if (!a.json.empty()) write_json(a.json, verify::check_to_json(c, sc, a.trajectory));
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check", "check a given trajectory: exact coverage, rigorous length, uncovered stretches, serving stations, "
               "and its gap to the exact optimum");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("trajectory", args->trajectory,
                  "trajectory file: JSON {\"waypoints\": [[x, y], ...], \"sequence\": [ids], \"times\": [s]} or CSV "
                  "with a header x,y[,t]")
      ->required();
  cmd->add_option("--json", args->json, "write the check as JSON to FILE, or - for stdout");
  cmd->add_option("--svg", args->svg, "draw the scenario, the trajectory (uncovered stretches highlighted) and the optimum");
  cmd->callback([args] { run_check(*args); });
}

}  // namespace cellfly::cli
