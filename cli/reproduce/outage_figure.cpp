#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cellfly/core/infeasibility_diagnosis.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/verify/figures/line_chart.hpp"
#include "cli_support.hpp"
#include "reproduce/reproduce_context.hpp"

namespace cellfly::cli::reproduce {

namespace {

// One planned point of the curve: the mission time at one T_max (NaN when infeasible).
struct OutageCurvePoint {
  double t_max_s = 0.0;
  bool feasible = false;
  double length_m = std::numeric_limits<double>::quiet_NaN();
  double time_s = std::numeric_limits<double>::quiet_NaN();
  double runtime_s = 0.0;
};

OutageCurvePoint outage_curve_point(const core::Scenario& base, const std::string& method, double grid_m,
                                    double t_max_s) {
  core::Scenario sc = base;
  sc.outage = {};
  sc.outage.max_duration_s = t_max_s;
  core::MethodParameters options;
  if (grid_m > 0.0) options.set("grid", grid_m);
  auto planner = core::make_planner(method, options);
  const auto t0 = std::chrono::steady_clock::now();
  const core::PlanResult r = planner->plan(sc);
  OutageCurvePoint p;
  p.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.t_max_s = t_max_s;
  p.feasible = r.feasible();
  if (p.feasible) {
    p.length_m = r.length;
    p.time_s = r.time;
  }
  return p;
}

// The least T_max that connects start and goal (0 when the coverage connects them), from the
// gaps between the disks (core::diagnose_infeasible), not from the outage planner.
double outage_feasibility_threshold_s(const core::Scenario& sc) {
  const core::PlanResult plain = core::make_planner(exact_method(), {})->plan(sc);
  if (plain.feasible()) return 0.0;
  const core::InfeasibilityDiagnosis d = core::diagnose_infeasible(sc, sc.start, sc.goal, plain.status);
  if (!d.bottleneck) return std::numeric_limits<double>::infinity();
  return d.bottleneck->distance / sc.uav.speed;
}

struct OutageMapCurves {
  std::string map;
  double threshold_s = 0.0;
  double straight_s = 0.0;
  std::vector<OutageCurvePoint> exact;
  std::vector<OutageCurvePoint> dp;
};

OutageMapCurves outage_map_curves(const core::Scenario& sc, const std::string& map, std::size_t samples,
                                  double grid_m) {
  OutageMapCurves c;
  c.map = map;
  c.threshold_s = outage_feasibility_threshold_s(sc);
  c.straight_s = (sc.goal - sc.start).norm() / sc.uav.speed;
  std::vector<double> t_values;
  // Denser where the time falls fastest, near 0: T_max = straight (i / (n - 1))^2.
  for (std::size_t i = 0; i < samples; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(samples - 1);
    t_values.push_back(i + 1 == samples ? c.straight_s : c.straight_s * u * u);
  }
  // Just above the threshold (exactly at it the limit equals a gap: docs/outage.md).
  if (c.threshold_s > 0.0 && std::isfinite(c.threshold_s)) t_values.push_back(c.threshold_s * (1.0 + 1e-6));
  std::sort(t_values.begin(), t_values.end());
  for (double t : t_values) {
    c.exact.push_back(outage_curve_point(sc, "outage", 0.0, t));
    c.dp.push_back(outage_curve_point(sc, "outage-dp", grid_m, t));
  }
  return c;
}

std::string outage_chart_svg(const OutageMapCurves& c, double grid_m) {
  verify::ChartOptions options;
  options.title = "Mission time vs the maximum outage duration, scenario " + c.map;
  options.x_label = "T_max (s)";
  options.y_label = "mission time (s)";
  verify::LineChart chart(options);
  verify::Series exact{"outage (exact)", {}, {}, verify::SeriesStyle::LineAndMarkers, "#1f77b4"};
  verify::Series dp{"outage-dp, grid " + fixed(grid_m, 0) + " m", {},        {},
                    verify::SeriesStyle::LineAndMarkers,          "#d62728", true};
  double low = std::numeric_limits<double>::infinity();
  double high = 0.0;
  for (const OutageCurvePoint& p : c.exact) {
    exact.x.push_back(p.t_max_s);
    exact.y.push_back(p.time_s);
    if (p.feasible) low = std::min(low, p.time_s);
  }
  for (const OutageCurvePoint& p : c.dp) {
    dp.x.push_back(p.t_max_s);
    dp.y.push_back(p.time_s);
    if (p.feasible) high = std::max(high, p.time_s);
  }
  chart.add(exact);
  chart.add(dp);
  if (c.threshold_s > 0.0 && std::isfinite(c.threshold_s) && std::isfinite(low)) {
    chart.add({"feasibility threshold " + fixed(c.threshold_s, 2) + " s",
               {c.threshold_s, c.threshold_s},
               {low, std::max(high, low)},
               verify::SeriesStyle::Line,
               "#555",
               true});
    chart.mark({c.threshold_s, low, "narrowest gap", "#555", true});
  }
  return chart.svg();
}

std::string outage_csv_rows(const OutageMapCurves& c, double grid_m) {
  std::string csv;
  auto rows = [&](const std::vector<OutageCurvePoint>& points, const std::string& method, const std::string& grid) {
    for (const OutageCurvePoint& p : points) {
      csv += c.map + "," + fixed(p.t_max_s, 9) + "," + method + "," + grid + "," + (p.feasible ? "1" : "0") + "," +
             (p.feasible ? fixed(p.length_m, 9) : "") + "," + (p.feasible ? fixed(p.time_s, 9) : "") + "," +
             fixed(p.runtime_s, 6) + "\n";
    }
  };
  rows(c.exact, "outage", "");
  rows(c.dp, "outage-dp", fixed(grid_m, 3));
  return csv;
}

}  // namespace

// Mission time against T_max, exact and grid DP, on the bundled map and a disconnected one;
// and the DP's length and time against its grid step (the comparison of [37]).
FigureOutput outage_figure(const Context& ctx) {
  const std::size_t samples = ctx.quick ? 6 : 25;
  const double grid_m = ctx.quick ? 100.0 : 50.0;
  const core::Scenario disconnected = read_scenario((scenarios_dir() / "disconnected.json").string());
  const std::vector<OutageMapCurves> maps = {outage_map_curves(ctx.scenario, ctx.map_name, samples, grid_m),
                                             outage_map_curves(disconnected, "disconnected", samples, grid_m)};
  FigureOutput f;
  std::string csv = "map,t_max_s,method,grid_m,feasible,length_m,time_s,runtime_s\n";
  std::string thresholds = "map,threshold_s,straight_s\n";
  std::string table = "| map | feasibility threshold | straight line |\n|---|---|---|\n";
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const OutageMapCurves& c = maps[i];
    f.files.push_back(save(ctx, i == 0 ? "outage_time_vs_tmax.svg" : "outage_time_vs_tmax_disconnected.svg",
                           outage_chart_svg(c, grid_m)));
    csv += outage_csv_rows(c, grid_m);
    thresholds += c.map + "," + fixed(c.threshold_s, 9) + "," + fixed(c.straight_s, 9) + "\n";
    table += "| " + c.map + " | " + fixed(c.threshold_s, 2) + " s | " + fixed(c.straight_s, 2) + " s |\n";
  }
  f.files.push_back(save(ctx, "outage_time_vs_tmax.csv", csv));
  f.files.push_back(save(ctx, "outage_thresholds.csv", thresholds));

  // The DP against its grid step at one tolerance, on the bundled map, next to the exact answer.
  const double t_max_s = 5.0;
  const std::vector<double> grids =
      ctx.quick ? std::vector<double>{200.0, 100.0} : std::vector<double>{100.0, 50.0, 25.0};
  const OutageCurvePoint exact = outage_curve_point(ctx.scenario, "outage", 0.0, t_max_s);
  std::string grid_csv = "method,grid_m,feasible,length_m,runtime_s\n";
  std::string grid_table = "| method | grid | length | above exact | runtime |\n|---|---|---|---|---|\n";
  auto grid_row = [&](const std::string& method, double grid, const OutageCurvePoint& p) {
    grid_csv += method + "," + (grid > 0.0 ? fixed(grid, 3) : "") + "," + (p.feasible ? "1" : "0") + "," +
                (p.feasible ? fixed(p.length_m, 9) : "") + "," + fixed(p.runtime_s, 6) + "\n";
    grid_table += "| " + method + " | " + (grid > 0.0 ? fixed(grid, 0) + " m" : "-") + " | " +
                  (p.feasible ? fixed(p.length_m, 1) + " m" : "none") + " | " +
                  (p.feasible && exact.feasible ? fixed(100.0 * (p.length_m / exact.length_m - 1.0), 2) + " %" : "-") +
                  " | " + fixed(p.runtime_s * 1e3, 1) + " ms |\n";
  };
  grid_row("outage", 0.0, exact);
  for (double g : grids) grid_row("outage-dp", g, outage_curve_point(ctx.scenario, "outage-dp", g, t_max_s));
  f.files.push_back(save(ctx, "outage_dp_grid.csv", grid_csv));
  f.summary = table + "\nAt T_max = " + fixed(t_max_s, 0) + " s on " + ctx.map_name + ":\n\n" + grid_table;
  return f;
}

}  // namespace cellfly::cli::reproduce
