#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "cellfly/core/geodetic/lonlat_scenario.hpp"
#include "cellfly/core/infeasibility_diagnosis.hpp"
#include "cellfly/core/io/diagnosis_output.hpp"
#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/io/timeseries_csv.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/scenario_links.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "geodetic_summary.hpp"
#include "geojson_output.hpp"
#include "mission_override.hpp"
#include "opencellid_options.hpp"
#include "outage_flags.hpp"

namespace cellfly::cli {

namespace {

struct PlanArgs {
  std::string scenario;
  std::string opencellid;
  OpenCellidOptionSet network;
  std::string queries;
  std::string json;
  std::string svg;
  MissionOverride mission;
  GeoJsonOutput geojson;
  std::string timeseries;
  double dt = 1.0;
  PlanOptionSet plan;
  InputOptionSet input;
  OutageFlags outage;
};

// In the scenario's coordinates.
std::string point_text(const core::Vec2& p, const core::Scenario& sc) {
  const core::Vec2 given = sc.projection ? sc.projection->to_lonlat(p) : p;
  std::ostringstream os;
  os << std::setprecision(9) << "(" << given.x() << ", " << given.y() << ")";
  return os.str();
}

// A queries file in the scenario's coordinates, in metres.
std::vector<core::Query> queries_file(const std::string& path, const core::Scenario& sc, const InputOptionSet& input) {
  std::vector<core::Query> queries = read_queries(path, input);
  if (!sc.projection) return queries;
  try {
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const std::string at = "queries[" + std::to_string(i) + "]";
      queries[i].start = core::checked_to_metres(*sc.projection, queries[i].start, at + ".start");
      queries[i].goal = core::checked_to_metres(*sc.projection, queries[i].goal, at + ".goal");
    }
  } catch (const core::ScenarioError& e) {
    throw core::ScenarioError(path + ": " + e.what());
  }
  return queries;
}

// Each line of `text` indented by two spaces (a query's diagnosis under its line).
std::string indented(const std::string& text) {
  std::string out;
  std::size_t from = 0;
  while (from < text.size()) {
    const std::size_t end = text.find('\n', from);
    out += "  " + text.substr(from, end - from + 1);
    if (end == std::string::npos) break;
    from = end + 1;
  }
  return out;
}

// One line per query.
std::string query_line(std::size_t i, const core::Query& q, const core::PlanResult& r, const core::Scenario& sc) {
  std::ostringstream os;
  os << "query " << i << ": " << point_text(q.start, sc) << " -> " << point_text(q.goal, sc) << "   ";
  if (!r.feasible()) {
    os << "feasible: no (" << core::to_string(r.status) << ")\n";
    return os.str();
  }
  os << std::fixed << std::setprecision(1) << "feasible: yes   length: " << r.length << " m   time: " << r.time
     << " s   stations: " << r.sequence.size() << "   handovers: " << r.handovers.size()
     << "   wall time: " << std::setprecision(3) << r.stats.wall_time_s * 1e3 << " ms\n";
  return os.str();
}

// Several start -> goal pairs on one network: the planner's plan_queries (global preprocesses
// the network once), one summary line and one plan object per query.
void run_queries(const PlanArgs& a, const core::Scenario& sc, const std::vector<core::Query>& queries) {
  auto planner = core::make_planner(a.plan.method, a.plan.resolved());
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<core::PlanResult> results = planner->plan_queries(sc, queries);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ostream& human = a.json == "-" || a.geojson.on_stdout() ? std::cerr : std::cout;
  human << "scenario: " << (sc.name.empty() ? "-" : sc.name) << " (" << sc.stations.size() << " stations, "
        << core::radius_text(sc) << ")   method: " << planner->name() << "   queries: " << queries.size()
        << "   wall time: " << std::fixed << std::setprecision(3) << wall * 1e3 << " ms\n";
  nlohmann::json list = nlohmann::json::array();
  std::vector<core::PlanDrawing> drawings;
  std::vector<const core::PlanResult*> paths;
  // One gap tree serves every disconnected query.
  std::unique_ptr<core::CoverageGapTree> gaps;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    human << query_line(i, queries[i], results[i], sc);
    core::Scenario one = sc;
    one.start = queries[i].start;
    one.goal = queries[i].goal;
    nlohmann::json doc = core::plan_to_json(results[i], one);
    doc["start"] = core::to_json(queries[i].start);
    doc["goal"] = core::to_json(queries[i].goal);
    if (!results[i].feasible()) {
      if (results[i].status == core::PlanStatus::Disconnected && !gaps)
        gaps = std::make_unique<core::CoverageGapTree>(sc);
      const core::InfeasibilityDiagnosis d =
          core::diagnose_infeasible(sc, queries[i].start, queries[i].goal, results[i].status, gaps.get());
      human << indented(core::diagnosis_text(d, one));
      doc["diagnosis"] = core::diagnosis_to_json(d, one);
    }
    doc.erase("radii");  // once, at the top level
    list.push_back(std::move(doc));
    if (results[i].feasible()) {
      drawings.push_back({&results[i], "query " + std::to_string(i), ""});
      paths.push_back(&results[i]);
    }
  }
  if (!a.svg.empty()) write_text(a.svg, core::plan_svg(sc, drawings, sc.name));
  a.geojson.write(sc, paths);
  if (!a.json.empty()) {
    write_json(a.json, {{"scenario", sc.name},
                        {"method", planner->name()},
                        {"wall_time_s", wall},
                        {"radii", core::radii_to_json(sc)},
                        {"queries", list}});
  }
}

// The scenario file, or an OpenCelliD export read directly (its report on stderr).
core::Scenario plan_network(const PlanArgs& a) {
  if (a.opencellid.empty() == a.scenario.empty()) {
    throw UsageError("give a scenario file or --opencellid FILE (one of them)");
  }
  if (a.scenario.empty()) {
    if (a.queries.empty() && (a.mission.start.empty() || a.mission.goal.empty())) {
      throw UsageError("--opencellid needs --start LON,LAT and --goal LON,LAT (or --queries FILE)");
    }
    core::Scenario sc = read_opencellid_scenario(a.opencellid, a.network, a.input.strict, std::cerr);
    if (a.input.margin_db) core::set_link_margin(sc, *a.input.margin_db, a.opencellid);
    return sc;
  }
  return read_scenario(a.scenario, a.input);
}

void run_plan(PlanArgs& a) {
  a.geojson.check_stdout(a.json);
  if (a.mission.given() && !a.queries.empty()) throw UsageError("--start/--goal and --queries exclude each other");
  core::Scenario sc = plan_network(a);
  a.outage.apply(sc, a.plan);
  // A mission on the command line replaces the file's start, goal and queries.
  if (a.mission.given()) {
    a.mission.apply(sc);
    sc.queries.clear();
  }
  const bool several = !a.queries.empty() || !sc.queries.empty();
  if (several && !a.timeseries.empty())
    throw UsageError("--timeseries samples one flight: it does not apply to several queries");
  if (!a.queries.empty()) return run_queries(a, sc, queries_file(a.queries, sc, a.input));
  if (!sc.queries.empty()) return run_queries(a, sc, sc.queries);
  auto planner = core::make_planner(a.plan.method, a.plan.resolved());
  const core::PlanResult result = planner->plan(sc);
  // With the JSON on stdout the summary goes to stderr, so stdout is exactly one object.
  std::ostream& human = a.json == "-" || a.geojson.on_stdout() ? std::cerr : std::cout;
  human << plan_summary(result, sc) << outage_summary(result);
  if (result.feasible()) human << geodetic_summary(sc, result.waypoints);
  nlohmann::json doc = core::plan_to_json(result, sc);
  if (!result.feasible()) {
    const core::InfeasibilityDiagnosis d = core::diagnose_infeasible(sc, sc.start, sc.goal, result.status);
    human << core::diagnosis_text(d, sc);
    doc["diagnosis"] = core::diagnosis_to_json(d, sc);
  }
  if (!a.svg.empty()) write_text(a.svg, core::plan_svg(sc, {{&result, "", ""}}, sc.name));
  a.geojson.write(sc, {&result});
  if (!a.timeseries.empty()) write_text(a.timeseries, flight_timeseries(sc, result, a.dt));
  if (!a.json.empty()) write_json(a.json, doc);
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "plan the minimum-time trajectory of a scenario");
  cmd->add_option("scenario", args->scenario, "scenario JSON file (or --opencellid FILE)");
  cmd->add_option("--opencellid", args->opencellid,
                  "plan on an OpenCelliD cell export (CSV or CSV.gz) read directly, as `cellfly import opencellid` "
                  "reads it (the options of group OpenCelliD); needs --start and --goal in LON,LAT")
      ->group("OpenCelliD");
  cmd->add_option("--queries", args->queries,
                  "plan every start/goal pair of this JSON file on the scenario's network instead of its own "
                  "start and goal: [{\"start\": [x, y], \"goal\": [x, y]}, ...]");
  cmd->add_option("--json", args->json, "write the result as JSON to FILE, or - for stdout");
  cmd->add_option("--svg", args->svg, "draw the scenario and trajectory to FILE");
  args->geojson.add_to(*cmd);
  args->mission.add_to(*cmd);
  add_timeseries_options(*cmd, args->timeseries, args->dt);
  args->plan.add_to(*cmd);
  args->input.add_to(*cmd);
  args->outage.add_to(*cmd);
  args->network.add_to(*cmd, "OpenCelliD");
  cmd->callback([args] { run_plan(*args); });
}

}  // namespace cellfly::cli
