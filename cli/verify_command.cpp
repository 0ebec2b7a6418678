#include <iostream>
#include <memory>

#include "cellfly/core/infeasibility_diagnosis.hpp"
#include "cellfly/core/io/diagnosis_output.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/verify/report_json.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "geodetic_summary.hpp"
#include "geojson_output.hpp"
#include "mission_override.hpp"

namespace cellfly::cli {

namespace {

struct VerifyArgs {
  std::string scenario;
  std::string json;
  std::string svg;
  std::size_t sequences = 0;
  MissionOverride mission;
  GeoJsonOutput geojson;
  std::string timeseries;
  double dt = 1.0;
  PlanOptionSet plan;
  InputOptionSet input;
};

void run_verify(const VerifyArgs& a) {
  a.geojson.check_stdout(a.json);
  core::Scenario sc = read_scenario(a.scenario, a.input);
  a.mission.apply(sc);
  const core::MethodParameters o = a.plan.resolved();
  const core::paper::SequenceSearchOptions search = core::paper::paper_search_options(o);
  verify::VerifyOptions options;
  options.max_sequences = a.sequences;
  verify::VerificationReport report;
  if (a.plan.method == "paper") {
    report = verify::verify_scenario(sc, search, options);
  } else {
    // Another method: verify its own sequence and path, or refuse before reporting anything.
    const std::unique_ptr<core::Planner> planner = core::make_planner(a.plan.method, o);
    const core::PlanResult plan = planner->plan(sc);
    if (plan.feasible() && !verify::verifiable(plan)) {
      throw UsageError("verify --method " + a.plan.method +
                       ": its path is not one handover point per region of a "
                       "station sequence, so it cannot be verified");
    }
    report = verify::verify_plan(sc, plan, options);
  }
  std::ostream& human = a.json == "-" || a.geojson.on_stdout() ? std::cerr : std::cout;
  human << verify::report_table(report, sc, options);
  nlohmann::json doc = verify::report_to_json(report, sc, options);
  if (report.plan.feasible()) {
    human << geodetic_summary(sc, report.plan.waypoints);
  } else {
    const core::InfeasibilityDiagnosis d = core::diagnose_infeasible(sc, sc.start, sc.goal, report.plan.status);
    human << core::diagnosis_text(d, sc);
    doc["diagnosis"] = core::diagnosis_to_json(d, sc);
  }
  if (!a.svg.empty()) write_text(a.svg, core::plan_svg(sc, {{&report.plan, "", ""}}, sc.name));
  a.geojson.write(sc, {&report.plan});
  if (!a.timeseries.empty()) write_text(a.timeseries, flight_timeseries(sc, report.plan, a.dt));
  if (!a.json.empty()) write_json(a.json, doc);
}

}  // namespace

void add_verify_command(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "plan (paper method by default: every candidate sequence; --method M: M's own sequence), then "
      "bracket each sequence's optimum with rigorous dual bounds, decide feasibility exactly and run "
      "numerical checks (solvers, Proposition 1, KKT)");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--json", args->json, "write the report as JSON to FILE, or - for stdout");
  cmd->add_option("--svg", args->svg, "draw the scenario and the planner's trajectory to FILE");
  cmd->add_option("--sequences", args->sequences, "verify the best K evaluated sequences (default: all)");
  args->geojson.add_to(*cmd);
  args->mission.add_to(*cmd);
  add_timeseries_options(*cmd, args->timeseries, args->dt);
  args->plan.add_to(*cmd);
  args->input.add_to(*cmd);
  cmd->callback([args] { run_verify(*args); });
}

}  // namespace cellfly::cli
