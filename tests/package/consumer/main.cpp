// Plans a scenario through the installed library with the CLI's default method and compares
// the result with the JSON that `cellfly plan SCENARIO --json FILE` wrote.
//   consumer SCENARIO CLI_PLAN_JSON    exit 0 only if both are feasible with the same length
#include <cmath>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cellfly/core/planner_registry.hpp"
#include "cellfly/core/scenario_json.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " SCENARIO CLI_PLAN_JSON\n";
    return 2;
  }
  try {
    const cellfly::core::Scenario scenario = cellfly::core::load_scenario(argv[1]);
    // The CLI's default method (PlanOptionSet in cli/cli_support.hpp); the check of the CLI's
    // "method" below fails if that default changes.
    const auto planner = cellfly::core::make_planner("paper");
    const cellfly::core::PlanResult result = planner->plan(scenario);
    std::ifstream in(argv[2]);
    const nlohmann::json cli = nlohmann::json::parse(in);
    std::cout << std::setprecision(17) << "method: " << planner->name() << "   feasible: " << result.feasible()
              << "   length: " << result.length << " m   cellfly plan: " << cli.at("method").get<std::string>() << ", "
              << cli.at("length") << " m\n";
    if (!result.feasible() || !cli.at("feasible").get<bool>()) return 1;
    if (cli.at("method").get<std::string>() != result.method) return 1;
    const double expected = cli.at("length").get<double>();
    return std::abs(result.length - expected) <= 1e-9 * expected ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}
