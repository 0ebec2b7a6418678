#include <deque>

#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/verify/figures/line_chart.hpp"
#include "reproduce/reproduce_context.hpp"

namespace cellfly::cli::reproduce {

// Fig. 9-10: Method II on Q points per lens approaches the paper method's length from above.
FigureOutput quantisation_figures(const Context& ctx) {
  const std::vector<int> qs{2, 4, 8, 16, 32};
  const core::PlanResult paper = timed_plan("paper", ctx.scenario).result;
  std::deque<core::PlanResult> m2;  // stable addresses for the drawings
  std::vector<core::PlanDrawing> drawings;
  verify::Series lengths{"Method II", {}, {}, verify::SeriesStyle::LineAndMarkers, "#2ca02c"};
  std::string table = "| Q | Method II length (m) | above paper |\n|---|---|---|\n";
  std::string csv = "q,length_m\n";
  for (int q : qs) {
    m2.push_back(timed_plan("method2", ctx.scenario, q).result);
    const core::PlanResult& r = m2.back();
    drawings.push_back({&r, "Method II, Q = " + std::to_string(q) + ": " + fixed(r.length, 1) + " m", ""});
    lengths.x.push_back(q);
    lengths.y.push_back(r.length);
    csv += std::to_string(q) + "," + fixed(r.length, 9) + "\n";
    table += "| " + std::to_string(q) + " | " + fixed(r.length, 1) + " | " +
             fixed(100.0 * (r.length / paper.length - 1.0), 2) + " % |\n";
  }
  drawings.push_back({&paper, "paper: " + fixed(paper.length, 1) + " m", "#1f77b4"});

  verify::ChartOptions options;
  options.title = "Fig. 10: Method II length vs Q, scenario " + ctx.map_name;
  options.x_label = "Q (points per lens)";
  options.y_label = "trajectory length (m)";
  options.x_scale = verify::AxisScale::Log;
  verify::LineChart chart(options);
  chart.add(lengths);
  chart.add({"paper",
             {qs.front() * 1.0, qs.back() * 1.0},
             {paper.length, paper.length},
             verify::SeriesStyle::Line,
             "#1f77b4",
             true});

  FigureOutput f;
  f.files.push_back(
      save(ctx, "fig09_method2_paths.svg",
           core::plan_svg(ctx.scenario, drawings,
                          "Fig. 9: Method II with Q = 2..32 vs the paper method, scenario " + ctx.map_name)));
  f.files.push_back(save(ctx, "fig10_length_vs_q.svg", chart.svg()));
  f.files.push_back(save(ctx, "fig10_length_vs_q.csv", csv));
  f.summary = "Paper method: " + fixed(paper.length, 1) + " m.\n\n" + table;
  return f;
}

}  // namespace cellfly::cli::reproduce
