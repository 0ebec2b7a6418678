#include <algorithm>

#include "cellfly/verify/figures/line_chart.hpp"
#include "reproduce/reproduce_context.hpp"

namespace cellfly::cli::reproduce {

// Beyond the paper: how far the paper method's length is above the exact optimum, over the
// seeded instances. Gaps below 1e-9 (rounding, either sign) are drawn at 1e-9.
FigureOutput gap_figure(const Context& ctx, const std::vector<InstanceRun>& runs) {
  constexpr double kFloor = 1e-9;
  std::vector<double> gaps;
  std::size_t above_1e6 = 0;
  for (const InstanceRun& r : runs) {
    if (!r.paper.feasible() || !r.exact.feasible()) continue;
    const double gap = (r.paper.length - r.exact.length) / r.exact.length;
    if (gap > 1e-6) ++above_1e6;
    gaps.push_back(std::max(gap, kFloor));
  }
  std::sort(gaps.begin(), gaps.end());
  verify::ChartOptions options;
  options.title = "Paper method's relative gap to the exact optimum (" + exact_method() + ")";
  options.x_label = "relative gap (paper - exact) / exact, floored at 1e-9";
  options.y_label = "fraction of instances";
  options.x_scale = verify::AxisScale::Log;
  options.y_range = std::make_pair(0.0, 1.0);
  options.legend = verify::LegendPosition::BottomRight;
  verify::LineChart chart(options);
  chart.add(verify::ecdf_series(gaps, std::to_string(gaps.size()) + " feasible instances, L = 10..30"));
  FigureOutput f;
  f.files.push_back(save(ctx, "gap_ecdf.svg", chart.svg()));
  const double max_gap = gaps.empty() ? 0.0 : gaps.back();
  f.summary = std::to_string(gaps.size()) + " instances feasible for both of " + std::to_string(runs.size()) + "; " +
              std::to_string(above_1e6) + " with a gap above 1e-6; largest gap " + fixed(100.0 * max_gap, 6) + " %.\n";
  return f;
}

}  // namespace cellfly::cli::reproduce
