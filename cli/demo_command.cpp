#include <filesystem>
#include <iomanip>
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
  const std::filesystem::path file =
      a.scenario.empty() ? scenarios_dir() / "default.json" : std::filesystem::path(a.scenario);
  const core::Scenario sc = read_scenario(file.string());
  const core::PlanResult paper = core::make_planner("paper")->plan(sc);
  // The paper's Fig. 7-8 comparison: Method I commits to one sequence by centre distances.
  const core::PlanResult method1 = core::make_planner("method1")->plan(sc);
  std::cout << "cellfly demo: " << file.string() << "\n" << plan_summary(paper, sc);
  if (paper.feasible() && method1.feasible()) {
    std::cout << "for comparison, method1 (centre-distance sequence): " << std::fixed << std::setprecision(1)
              << method1.length << " m, " << 100.0 * (method1.length / paper.length - 1.0) << " % longer\n";
  }
  const std::filesystem::path out(a.out);
  write_json((out / "plan.json").string(), core::plan_to_json(paper, sc));
  write_text((out / "plan.svg").string(), core::plan_svg(sc, {{&paper, "", ""}, {&method1, "", "#7f7f7f"}}, sc.name));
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
