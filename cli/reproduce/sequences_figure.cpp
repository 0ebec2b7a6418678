#include "cellfly/core/io/plan_svg.hpp"
#include "reproduce/reproduce_context.hpp"
#include "reproduce/sequence_text.hpp"

namespace cellfly::cli::reproduce {

// Fig. 7-8: Method I commits to the sequence of the centre-distance shortest path; the paper
// method searches the sequences and keeps the shortest trajectory.
FigureOutput sequences_figure(const Context& ctx) {
  const core::PlanResult m1 = timed_plan("method1", ctx.scenario).result;
  const core::PlanResult paper = timed_plan("paper", ctx.scenario).result;
  const std::string svg = core::plan_svg(
      ctx.scenario,
      {{&m1, "Method I: " + sequence_text(ctx.scenario, m1) + ", " + fixed(m1.length, 1) + " m", "#ff7f0e"},
       {&paper, "paper: " + sequence_text(ctx.scenario, paper) + ", " + fixed(paper.length, 1) + " m", "#1f77b4"}},
      "Fig. 7-8: two candidate sequences, scenario " + ctx.map_name);
  FigureOutput f;
  f.files.push_back(save(ctx, "fig07_08_sequences.svg", svg));
  f.summary = "Method I sequence " + sequence_text(ctx.scenario, m1) + ": " + fixed(m1.length, 1) +
              " m; paper sequence " + sequence_text(ctx.scenario, paper) + ": " + fixed(paper.length, 1) +
              " m (Method I longer by " + fixed(100.0 * (m1.length / paper.length - 1.0), 2) + " %).\n";
  return f;
}

}  // namespace cellfly::cli::reproduce
