#include <iostream>
#include <memory>

#include "cellfly/core/infeasibility_diagnosis.hpp"
#include "cellfly/core/outage/outage_method.hpp"
#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/paper/paper_method.hpp"
#include "cellfly/core/io/diagnosis_output.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/verify/outage_report_json.hpp"
#include "cellfly/verify/outage_verifier.hpp"
#include "cellfly/verify/report_json.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "geodetic_summary.hpp"
#include "geojson_output.hpp"
#include "mission_override.hpp"
#include "outage_flags.hpp"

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
  OutageFlags outage;
};

// The outage search's caps of a method that plans with outage legs.
core::outage::OutageSearchOptions outage_search_of(const std::string& method, const core::MethodParameters& o) {
  if (method == "outage") return core::outage::outage_search_options(o);
  const core::paper::SequenceSearchOptions paper = core::paper::paper_search_options(o);
  core::outage::OutageSearchOptions s;
  s.branch_and_bound = paper.branch_and_bound;
  s.max_sequences = paper.max_sequences;
  s.max_expansions = paper.max_expansions;
  return s;
}

// The answer of a method planning with outage legs (outage, or paper under positive limits): its sequence by the three
// solvers, the bracket, the pieces.
void run_verify_outage(const VerifyArgs& a, const core::Scenario& sc, const core::MethodParameters& o) {
  const core::PlanResult plan = core::make_planner(a.plan.method, o)->plan(sc);
  verify::VerifyOptions options;
  const verify::OutageVerification v =
      verify::verify_outage_plan(sc, plan, outage_search_of(a.plan.method, o), options);
  std::ostream& human = a.json == "-" || a.geojson.on_stdout() ? std::cerr : std::cout;
  human << verify::outage_verification_table(v, plan, sc, options);
  core::PlanResult measured = plan;
  if (plan.feasible()) measured.outage = v.outages;
  human << outage_summary(measured);
  nlohmann::json doc = verify::outage_verification_to_json(v, plan, sc, options);
  if (plan.feasible()) {
    human << geodetic_summary(sc, plan.waypoints);
  } else {
    const core::InfeasibilityDiagnosis d = core::diagnose_infeasible(sc, sc.start, sc.goal, plan.status);
    human << core::diagnosis_text(d, sc);
    doc["diagnosis"] = core::diagnosis_to_json(d, sc);
  }
  if (!a.svg.empty()) write_text(a.svg, core::plan_svg(sc, {{&plan, "", ""}}, sc.name));
  a.geojson.write(sc, {&plan});
  if (!a.timeseries.empty()) write_text(a.timeseries, flight_timeseries(sc, plan, a.dt));
  if (!a.json.empty()) write_json(a.json, doc);
}

void run_verify(VerifyArgs& a) {
  a.geojson.check_stdout(a.json);
  core::Scenario sc = read_scenario(a.scenario, a.input);
  a.outage.apply(sc, a.plan);
  a.mission.apply(sc);
  const core::MethodParameters o = a.plan.resolved();
  const bool outage_legs = sc.outage.any() && !core::outage::outage_lengths(sc).zero();
  if (a.plan.method == "outage" || (a.plan.method == "paper" && outage_legs)) return run_verify_outage(a, sc, o);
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
  args->outage.add_to(*cmd);
  cmd->callback([args] { run_verify(*args); });
}

}  // namespace cellfly::cli
