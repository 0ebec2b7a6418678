#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "outage_flags.hpp"

namespace cellfly::cli {

namespace {

struct PlanArgs {
  std::string scenario;
  std::string queries;
  std::string json;
  std::string svg;
  PlanOptionSet plan;
  OutageFlags outage;
};

std::string point_text(const core::Vec2& p) {
  std::ostringstream os;
  os << std::setprecision(9) << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

// One line per query.
std::string query_line(std::size_t i, const core::Query& q, const core::PlanResult& r) {
  std::ostringstream os;
  os << "query " << i << ": " << point_text(q.start) << " -> " << point_text(q.goal) << "   ";
  if (!r.feasible()) {
    os << "feasible: no (" << core::to_string(r.status) << ")\n";
    return os.str();
  }
  os << std::fixed << std::setprecision(1) << "feasible: yes   length: " << r.length << " m   time: " << r.time
     << " s   stations: " << r.sequence.size() << "   handovers: " << r.handovers.size() << "   wall time: "
     << std::setprecision(3) << r.stats.wall_time_s * 1e3 << " ms\n";
  return os.str();
}

// Several start -> goal pairs on one network: the planner's plan_queries (global preprocesses
// the network once), one summary line and one plan object per query.
void run_queries(const PlanArgs& a, const core::Scenario& sc, const std::vector<core::Query>& queries) {
  auto planner = core::make_planner(a.plan.method, a.plan.resolved());
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<core::PlanResult> results = planner->plan_queries(sc, queries);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ostream& human = a.json == "-" ? std::cerr : std::cout;
  human << "scenario: " << (sc.name.empty() ? "-" : sc.name) << " (" << sc.stations.size()
        << " stations)   method: " << planner->name() << "   queries: " << queries.size() << "   wall time: "
        << std::fixed << std::setprecision(3) << wall * 1e3 << " ms\n";
  nlohmann::json list = nlohmann::json::array();
  std::vector<core::PlanDrawing> drawings;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    human << query_line(i, queries[i], results[i]);
    core::Scenario one = sc;
    one.start = queries[i].start;
    one.goal = queries[i].goal;
    nlohmann::json doc = core::plan_to_json(results[i], one);
    doc["start"] = core::to_json(queries[i].start);
    doc["goal"] = core::to_json(queries[i].goal);
    list.push_back(std::move(doc));
    if (results[i].feasible()) drawings.push_back({&results[i], "query " + std::to_string(i), ""});
  }
  if (!a.svg.empty()) write_text(a.svg, core::plan_svg(sc, drawings, sc.name));
  if (!a.json.empty()) {
    write_json(a.json, {{"scenario", sc.name}, {"method", planner->name()}, {"wall_time_s", wall}, {"queries", list}});
  }
}

void run_plan(PlanArgs& a) {
  core::Scenario sc = core::load_scenario(a.scenario);
  a.outage.apply(sc, a.plan);
  if (!a.queries.empty()) return run_queries(a, sc, core::load_queries(a.queries));
  if (!sc.queries.empty()) return run_queries(a, sc, sc.queries);
  auto planner = core::make_planner(a.plan.method, a.plan.resolved());
  const core::PlanResult result = planner->plan(sc);
  // With the JSON on stdout the summary goes to stderr, so stdout is exactly one object.
  std::ostream& human = a.json == "-" ? std::cerr : std::cout;
  human << plan_summary(result, sc) << outage_summary(result);
  if (!a.svg.empty()) write_text(a.svg, core::plan_svg(sc, {{&result, "", ""}}, sc.name));
  if (!a.json.empty()) write_json(a.json, core::plan_to_json(result, sc));
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "plan the minimum-time trajectory of a scenario");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--queries", args->queries,
                  "plan every start/goal pair of this JSON file on the scenario's network instead of its own "
                  "start and goal: [{\"start\": [x, y], \"goal\": [x, y]}, ...]");
  cmd->add_option("--json", args->json, "write the result as JSON to FILE, or - for stdout");
  cmd->add_option("--svg", args->svg, "draw the scenario and trajectory to FILE");
  args->plan.add_to(*cmd);
  args->outage.add_to(*cmd);
  cmd->callback([args] { run_plan(*args); });
}

}  // namespace cellfly::cli
