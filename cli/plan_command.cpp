#include <iostream>
#include <memory>

#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace cellfly::cli {

namespace {

struct PlanArgs {
  std::string scenario;
  std::string json;
  std::string svg;
  PlanOptionSet plan;
};

void run_plan(const PlanArgs& a) {
  const core::Scenario sc = core::load_scenario(a.scenario);
  auto planner = core::make_planner(a.plan.method, a.plan.resolved());
  const core::PlanResult result = planner->plan(sc);
  // With the JSON on stdout the summary goes to stderr, so stdout is exactly one object.
  std::ostream& human = a.json == "-" ? std::cerr : std::cout;
  human << plan_summary(result, sc);
  if (!a.svg.empty()) write_text(a.svg, core::plan_svg(sc, {{&result, "", ""}}, sc.name));
  if (!a.json.empty()) write_json(a.json, core::plan_to_json(result, sc));
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "plan the minimum-time trajectory of a scenario");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--json", args->json, "write the result as JSON to FILE, or - for stdout");
  cmd->add_option("--svg", args->svg, "draw the scenario and trajectory to FILE");
  args->plan.add_to(*cmd);
  cmd->callback([args] { run_plan(*args); });
}

}  // namespace cellfly::cli
