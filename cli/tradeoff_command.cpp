#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cellfly/core/energy/rotary_wing_power.hpp"
#include "cellfly/core/energy/time_energy_tradeoff.hpp"
#include "cellfly/core/io/tradeoff_csv.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/verify/figures/tradeoff_figure.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace cellfly::cli {

namespace {

struct TradeoffArgs {
  std::string scenario;
  std::string svg;
  std::string csv;
  std::size_t samples = 101;
  PlanOptionSet plan;
  InputOptionSet input;
};

std::string speeds_summary(const core::EnergyParams& e, double max_speed) {
  const double v_mp = core::minimum_power_speed(e, max_speed);
  const double v_mr = core::minimum_energy_speed(e, max_speed);
  std::ostringstream os;
  os << std::fixed << std::setprecision(2);
  os << "minimum-power speed V_mp: " << v_mp << " m/s (P = " << std::setprecision(1) << core::propulsion_power(e, v_mp)
     << " W; hover " << core::propulsion_power(e, 0.0) << " W)\n";
  os << std::setprecision(2) << "minimum-energy speed V_mr: " << v_mr << " m/s (E/D = " << std::setprecision(3)
     << core::energy_per_metre(e, v_mr) << " J/m)\n";
  return os.str();
}

void run_tradeoff(const TradeoffArgs& a) {
  const core::Scenario sc = read_scenario(a.scenario, a.input);
  auto planner = core::make_planner(a.plan.method, a.plan.resolved());
  const core::PlanResult result = planner->plan(sc);
  const core::EnergyParams& e = sc.uav.energy;
  std::cout << "scenario: " << (sc.name.empty() ? "-" : sc.name) << " (" << sc.stations.size() << " stations)"
            << "   method: " << result.method << '\n';
  std::cout << speeds_summary(e, sc.uav.max_speed);
  if (!result.feasible()) {
    std::cout << "feasible: no (" << core::to_string(result.status)
              << "): no path, so no time-energy trade-off; nothing written\n";
    return;
  }
  const core::TimeEnergyTradeoff t = core::time_energy_tradeoff(e, result.length, sc.uav.max_speed, a.samples);
  std::cout << std::fixed << std::setprecision(1);
  std::cout << "path length D: " << t.distance << " m   Vmax: " << t.max_speed << " m/s\n";
  std::cout << "(Tmin, E_Tmin):  (" << t.min_time.time << " s, " << t.min_time.energy / 1000.0 << " kJ) at Vmax\n";
  std::cout << "(T_Emin, Emin):  (" << t.min_energy.time << " s, " << t.min_energy.energy / 1000.0 << " kJ) at V_mr\n";
  const std::string context = (sc.name.empty() ? a.scenario : sc.name) + ", method " + result.method;
  if (!a.csv.empty()) {
    write_text(a.csv, core::tradeoff_csv(t, context));
    std::cout << "wrote " << a.csv << " (" << t.boundary.size() << " boundary points)\n";
  }
  if (!a.svg.empty()) {
    write_text(a.svg, verify::tradeoff_svg(e, t, "Time-energy trade-off: " + context));
    std::cout << "wrote " << a.svg << '\n';
  }
}

}  // namespace

void add_tradeoff_command(CLI::App& app) {
  auto args = std::make_shared<TradeoffArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tradeoff", "time-energy trade-off of the optimal path at constant speeds (rotary-wing power model)");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--svg", args->svg, "plot the Pareto boundary to FILE");
  cmd->add_option("--csv", args->csv, "write the boundary (speed, time, energy) to FILE");
  cmd->add_option("--samples", args->samples, "points on the boundary")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
  args->plan.add_to(*cmd);
  args->input.add_to(*cmd);
  cmd->callback([args] { run_tradeoff(*args); });
}

}  // namespace cellfly::cli
