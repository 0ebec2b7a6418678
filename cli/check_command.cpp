// cellfly check SCENARIO TRAJECTORY: is a given path inside the coverage, how long is it, and how
// far from the optimum (docs/cli.md, docs/verification.md).

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cellfly/core/infeasibility_diagnosis.hpp"
#include "cellfly/core/io/diagnosis_output.hpp"
#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/outage_pieces.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/verify/check_json.hpp"
#include "cellfly/core/scenario_links.hpp"
#include "cellfly/verify/check_trajectory.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "geodetic_summary.hpp"
#include "geojson_output.hpp"
#include "mission_override.hpp"
#include "outage_flags.hpp"
#include "trajectory_file.hpp"

namespace cellfly::cli {

namespace {

struct CheckArgs {
  std::string scenario;
  std::string trajectory;
  std::string json;
  std::string svg;
  std::string timeseries;
  double dt = 1.0;
  MissionOverride mission;
  GeoJsonOutput geojson;
  InputOptionSet input;
  OutageFlags outage;
};

std::string summary(const verify::TrajectoryCheck& c, const core::Scenario& sc, std::size_t waypoints) {
  std::ostringstream os;
  os << std::setprecision(9);
  os << "scenario: " << (sc.name.empty() ? "-" : sc.name) << " (" << sc.stations.size() << " stations, "
     << core::radius_text(sc) << ")   trajectory: " << waypoints << " waypoints\n";
  os << "feasible (exact): " << (c.feasible ? "yes" : "no") << "   length: " << c.length << " m (proved in ["
     << std::setprecision(17) << c.length_bounds[0] << ", " << c.length_bounds[1] << "])\n"
     << std::setprecision(9);
  if (!c.feasible) {
    os << "uncovered: " << c.uncovered.size() << " stretches, " << c.uncovered_length
       << " m (approximate); first leaves at (" << c.first_uncovered->x() << ", " << c.first_uncovered->y()
       << "); at most " << c.max_violation_m << " m from the coverage (proved)\n";
  }
  os << "min margin: " << c.min_margin_m << " m (approximate)   legs: " << c.legs.size()
     << "   handovers: " << c.handovers.size() << "\n";
  if (c.optimum) {
    os << "optimum (global): " << c.optimum->length << " m   gap: ";
    if (c.gap) {
      os << *c.gap << "\n";
    } else {
      os << "- (zero-length optimum)\n";
    }
    if (c.optimum->proved) {
      os << "optimum proved: no path in the coverage is shorter than " << std::setprecision(17)
         << *c.optimum->lower_bound << " m, its path is covered (exact) and at most " << c.optimum->upper_bound
         << " m long\n"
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
    os << "optimum for the given sequence: " << c.sequence_optimum->length
       << " m (proved >= " << c.sequence_optimum->lower_bound << ")\n";
  }
  if (c.max_speed) os << "duration: " << *c.duration_s << " s   max speed: " << *c.max_speed << " m/s\n";
  os << "wall time: " << std::fixed << std::setprecision(3) << c.wall_time_s * 1e3 << " ms\n";
  return os.str();
}

// The status of the optimum's search (check_trajectory's optimum_status) as a PlanStatus.
core::PlanStatus optimum_plan_status(const std::string& status) {
  for (const core::PlanStatus s :
       {core::PlanStatus::StartUncovered, core::PlanStatus::GoalUncovered, core::PlanStatus::Disconnected}) {
    if (status == core::to_string(s)) return s;
  }
  return core::PlanStatus::Planned;
}

void run_check(const CheckArgs& a) {
  a.geojson.check_stdout(a.json);
  core::Scenario sc = read_scenario(a.scenario, a.input);
  a.mission.apply(sc);
  a.outage.apply_limits(sc);
  core::InputWarnings warnings = a.input.warnings();
  TrajectoryFile file = load_trajectory(a.trajectory, sc, warnings);
  print_warnings(warnings);
  file.trajectory.waypoints = waypoints_in_metres(sc, file.trajectory.waypoints, a.trajectory);
  const verify::PreparedNetwork network(sc);
  const verify::TrajectoryCheck c = verify::check_trajectory(network, sc, file.trajectory);
  for (const std::string& w : c.warnings) std::cerr << "cellfly: warning: " << a.trajectory << ": " << w << '\n';
  std::ostream& human = a.json == "-" || a.geojson.on_stdout() ? std::cerr : std::cout;
  human << summary(c, sc, file.trajectory.waypoints.size());
  human << geodetic_summary(sc, file.trajectory.waypoints);
  nlohmann::json doc = verify::check_to_json(c, sc, a.trajectory);
  if (const core::PlanStatus status = optimum_plan_status(c.optimum_status); status != core::PlanStatus::Planned) {
    const std::vector<core::Vec2>& w = file.trajectory.waypoints;
    const core::InfeasibilityDiagnosis d = core::diagnose_infeasible(sc, w.front(), w.back(), status);
    human << core::diagnosis_text(d, sc);
    doc["diagnosis"] = core::diagnosis_to_json(d, sc);
  }
  core::PlanResult path;
  path.method = "trajectory";
  path.length = c.length;
  path.time = c.duration_s ? *c.duration_s : c.length / sc.uav.speed;
  path.waypoints = file.trajectory.waypoints;
  for (const verify::HandoverPoint& h : c.handovers)
    path.handovers.push_back({h.point, h.from, h.to, core::HandoverKind::NonTurning});
  core::PlanResult optimum;
  if (c.optimum) {
    optimum.method = "global";
    optimum.length = c.optimum->length;
    optimum.time = c.optimum->length / sc.uav.speed;
    optimum.waypoints = c.optimum->waypoints;
  }
  std::vector<const core::PlanResult*> paths{&path};
  if (c.optimum) paths.push_back(&optimum);
  a.geojson.write(sc, paths);
  if (!a.timeseries.empty()) write_text(a.timeseries, flight_timeseries(sc, path, a.dt));
  // With outage limits (the scenario's or the flags'): the pieces outside the coverage and
  // whether they meet them.
  const core::PlanResult outages = outage_check(sc, file.trajectory.waypoints);
  if (sc.outage.any()) human << outage_summary(outages);
  if (!a.svg.empty()) {
    std::ostringstream label;
    label << std::fixed << std::setprecision(1) << "trajectory: " << c.length << " m";
    if (!c.feasible) label << ", " << c.uncovered_length << " m uncovered (magenta)";
    std::vector<core::PlanDrawing> drawings{{&path, label.str(), "#d62728"}};
    if (c.optimum) drawings.push_back({&optimum, "", "#1f77b4"});
    std::vector<std::vector<core::Vec2>> highlights;
    for (const verify::UncoveredStretch& s : c.uncovered) highlights.push_back(s.points);
    write_text(a.svg, core::plan_svg(sc, drawings, sc.name, highlights));
  }
  if (sc.outage.any()) {
    const nlohmann::json o = core::plan_to_json(outages, sc);
    for (const char* key :
         {"outages", "outage_max_duration", "outage_total_duration", "outage_limits", "outage_limits_met"}) {
      doc[key] = o[key];
    }
    doc["outage_pieces_within_max"] = core::pieces_within_max(*outages.outage);
  }
  if (!a.json.empty()) write_json(a.json, doc);
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "check a given trajectory: exact coverage, rigorous length, uncovered stretches, serving stations, "
      "and its gap to the exact optimum");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("trajectory", args->trajectory,
                  "trajectory file: JSON {\"waypoints\": [[x, y], ...], \"sequence\": [ids], \"times\": [s]} or CSV "
                  "with a header x,y[,t]")
      ->required();
  cmd->add_option("--json", args->json, "write the check as JSON to FILE, or - for stdout");
  cmd->add_option("--svg", args->svg,
                  "draw the scenario, the trajectory (uncovered stretches highlighted) and the optimum");
  add_timeseries_options(*cmd, args->timeseries, args->dt);
  args->geojson.add_to(*cmd);
  args->mission.add_to(*cmd);
  args->input.add_to(*cmd);
  args->outage.add_to(*cmd);
  cmd->callback([args] { run_check(*args); });
}

}  // namespace cellfly::cli
