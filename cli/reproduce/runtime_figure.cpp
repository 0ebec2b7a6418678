#include <algorithm>
#include <cmath>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/verify/figures/line_chart.hpp"
#include "reproduce/reproduce_context.hpp"

namespace cellfly::cli::reproduce {

// Beyond the paper: median wall time of each method against L on uniform maps whose area
// grows with L (constant station density: 20 stations per 3 km x 3 km).
FigureOutput runtime_figure(const Context& ctx) {
  const std::vector<std::size_t> ls = ctx.quick ? std::vector<std::size_t>{5, 10, 20}
                                                : std::vector<std::size_t>{5, 10, 20, 40, 80, 160, 320, 640, 1280};
  const std::size_t per_l = ctx.quick ? 1 : 9;
  verify::ChartOptions options;
  options.title = "Runtime vs number of stations L";
  options.x_label = "L (stations)";
  options.y_label = "median wall time (s)";
  options.x_scale = verify::AxisScale::Log;
  options.y_scale = verify::AxisScale::Log;
  options.legend = verify::LegendPosition::TopLeft;
  verify::LineChart chart(options);
  std::string table = "| L |";
  for (const std::string& m : compared_methods()) table += " " + m + " (ms) |";
  table += "\n|---|";
  for (std::size_t k = 0; k < compared_methods().size(); ++k) table += "---|";
  table += "\n";
  std::vector<std::vector<double>> medians(ls.size());
  for (const std::string& m : compared_methods()) {
    verify::Series s{m == "method2" ? "method2 (Q = 8)" : m, {}, {}, verify::SeriesStyle::LineAndMarkers, ""};
    for (std::size_t li = 0; li < ls.size(); ++li) {
      core::LayoutOptions layout;
      layout.stations = ls[li];
      layout.width = layout.height = 3000.0 * std::sqrt(static_cast<double>(ls[li]) / 20.0);
      std::vector<double> times;
      for (std::size_t i = 0; i < per_l; ++i) {
        const core::Scenario sc = core::generate_instance(layout, core::instance_seed(ctx.seed + 1, ls[li] * 1000 + i));
        times.push_back(timed_plan(m, sc).seconds);
      }
      std::sort(times.begin(), times.end());
      s.x.push_back(static_cast<double>(ls[li]));
      s.y.push_back(times[times.size() / 2]);
      medians[li].push_back(times[times.size() / 2]);
    }
    chart.add(s);
  }
  for (std::size_t li = 0; li < ls.size(); ++li) {
    table += "| " + std::to_string(ls[li]) + " |";
    for (double t : medians[li]) table += " " + fixed(1000.0 * t, 2) + " |";
    table += "\n";
  }
  FigureOutput f;
  f.files.push_back(save(ctx, "runtime_vs_l.svg", chart.svg()));
  f.summary = std::to_string(per_l) + " instance(s) per L, median shown.\n\n" + table;
  return f;
}

}  // namespace cellfly::cli::reproduce
