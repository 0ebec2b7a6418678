#include <algorithm>
#include <map>

#include "cellfly/verify/figures/line_chart.hpp"
#include "reproduce/reproduce_context.hpp"

namespace cellfly::cli::reproduce {

// Fig. 11: sweeps of the alternating handover iteration on the best sequence against the
// number N of stations in that sequence.
FigureOutput iterations_figure(const Context& ctx, const std::vector<InstanceRun>& runs) {
  verify::Series points{"one instance", {}, {}, verify::SeriesStyle::Markers, "#1f77b4"};
  std::map<std::size_t, std::vector<double>> by_n;
  for (const InstanceRun& r : runs) {
    if (!r.paper.feasible()) continue;
    const std::size_t n = r.paper.sequence.size();
    const auto it = static_cast<double>(r.paper.stats.iterations);
    points.x.push_back(static_cast<double>(n));
    points.y.push_back(it);
    by_n[n].push_back(it);
  }
  verify::Series median{"median per N", {}, {}, verify::SeriesStyle::LineAndMarkers, "#d62728"};
  std::string table = "| N | instances | median iterations | max |\n|---|---|---|---|\n";
  for (auto& [n, its] : by_n) {
    std::sort(its.begin(), its.end());
    const std::size_t k = its.size();
    const double med = k % 2 == 1 ? its[k / 2] : 0.5 * (its[k / 2 - 1] + its[k / 2]);
    median.x.push_back(static_cast<double>(n));
    median.y.push_back(med);
    table += "| " + std::to_string(n) + " | " + std::to_string(k) + " | " + fixed(med, 1) + " | " +
             fixed(its.back(), 0) + " |\n";
  }
  verify::ChartOptions options;
  options.title = "Fig. 11: handover iterations vs GBSs in the sequence";
  options.x_label = "N (stations in the association sequence)";
  options.y_label = "iterations (sweeps) to converge";
  options.legend = verify::LegendPosition::TopLeft;
  verify::LineChart chart(options);
  chart.add(points);
  chart.add(median);
  FigureOutput f;
  f.files.push_back(save(ctx, "fig11_iterations.svg", chart.svg()));
  f.summary =
      std::to_string(points.x.size()) + " feasible instances of " + std::to_string(runs.size()) + ".\n\n" + table;
  return f;
}

}  // namespace cellfly::cli::reproduce
