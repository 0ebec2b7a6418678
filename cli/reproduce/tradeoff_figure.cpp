#include "cellfly/core/energy/time_energy_tradeoff.hpp"
#include "cellfly/verify/figures/tradeoff_figure.hpp"
#include "reproduce/reproduce_context.hpp"

namespace cellfly::cli::reproduce {

// Fig. 13: the time-energy Pareto boundary of the shortest path on the map.
FigureOutput tradeoff_figure(const Context& ctx) {
  const core::PlanResult r = timed_plan(exact_method(), ctx.scenario).result;
  const core::TimeEnergyTradeoff t =
      core::time_energy_tradeoff(ctx.scenario.uav.energy, r.length, ctx.scenario.uav.max_speed);
  FigureOutput f;
  f.files.push_back(save(
      ctx, "fig13_tradeoff.svg",
      verify::tradeoff_svg(ctx.scenario.uav.energy, t, "Fig. 13: time-energy trade-off, scenario " + ctx.map_name)));
  f.summary = "D = " + fixed(t.distance, 1) + " m; (Tmin, E_Tmin) = (" + fixed(t.min_time.time, 1) + " s, " +
              fixed(t.min_time.energy / 1000.0, 1) + " kJ) at Vmax = " + fixed(t.max_speed, 1) +
              " m/s; (T_Emin, Emin) = (" + fixed(t.min_energy.time, 1) + " s, " +
              fixed(t.min_energy.energy / 1000.0, 1) + " kJ) at V_mr = " + fixed(t.min_energy_speed, 2) + " m/s.\n";
  return f;
}

}  // namespace cellfly::cli::reproduce
