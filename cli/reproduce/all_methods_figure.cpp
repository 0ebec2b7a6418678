#include <deque>
#include <sstream>

#include "cellfly/core/io/plan_svg.hpp"
#include "reproduce/reproduce_context.hpp"
#include "reproduce/sequence_text.hpp"

namespace cellfly::cli::reproduce {

// Fig. 12 and Table 3: every method on the map, completion time at the scenario's cruise speed
// (uav.speed; 30 m/s in the paper and in the bundled default map).
FigureOutput all_methods_figure(const Context& ctx) {
  std::deque<TimedPlan> plans;
  std::vector<core::PlanDrawing> drawings;
  std::string csv = "method,feasible,length_m,time_s,sequence,runtime_s\n";
  const double speed = ctx.scenario.uav.speed;
  std::ostringstream speed_text;  // as the scenario gives it: 30, 22.5
  speed_text << speed;
  std::string table = "| method | length (m) | time at " + speed_text.str() +
                      " m/s (s) | sequence | runtime (ms) |\n|---|---|---|---|---|\n";
  for (const std::string& m : compared_methods()) {
    plans.push_back(timed_plan(m, ctx.scenario));
    const core::PlanResult& r = plans.back().result;
    const std::string name = m == "method2" ? "method2 (Q = 8)" : m;
    drawings.push_back({&r, name + ": " + fixed(r.length, 1) + " m", ""});
    const double time = r.length / speed;
    csv += name + "," + (r.feasible() ? "1" : "0") + "," + fixed(r.length, 9) + "," + fixed(time, 9) + "," +
           sequence_text(ctx.scenario, r) + "," + fixed(plans.back().seconds, 6) + "\n";
    table += "| " + name + " | " + fixed(r.length, 1) + " | " + fixed(time, 2) + " | " +
             sequence_text(ctx.scenario, r) + " | " + fixed(1000.0 * plans.back().seconds, 2) + " |\n";
  }
  FigureOutput f;
  f.files.push_back(save(ctx, "fig12_all_methods.svg",
                         core::plan_svg(ctx.scenario, drawings, "Fig. 12: all methods, scenario " + ctx.map_name)));
  f.files.push_back(save(ctx, "table3_completion_times.csv", csv));
  f.summary = table;
  return f;
}

}  // namespace cellfly::cli::reproduce
