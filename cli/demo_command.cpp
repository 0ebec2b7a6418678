#include <filesystem>
#include <iostream>
#include <memory>

#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace cellfly::cli {

namespace {

struct DemoArgs {
  std::string out = "out/demo";
  std::string scenario;
};

void run_demo(const DemoArgs& a) {
  const std::filesystem::path file = a.scenario.empty() ? scenarios_dir() / "default.json" : std::filesystem::path(a.scenario);
  const core::Scenario sc = core::load_scenario(file);
  auto planner = core::make_planner("paper");
  const core::PlanResult result = planner->plan(sc);
  std::cout << "cellfly demo: " << file.string() << "\n" << plan_summary(result, sc);
  const std::filesystem::path out(a.out);
  write_json((out / "plan.json").string(), core::plan_to_json(result, sc));
  write_text((out / "plan.svg").string(), core::plan_svg(sc, {{&result, "", ""}}, sc.name));
  std::cout << "wrote " << (out / "plan.json").string() << " and " << (out / "plan.svg").string() << '\n';
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "plan the bundled default scenario and write JSON and SVG");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--scenario", args->scenario, "another scenario instead of the bundled default");
  cmd->callback([args] { run_demo(*args); });
}

}  // namespace cellfly::cli
