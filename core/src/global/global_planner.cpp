#include "cellfly/core/global/global_planner.hpp"

#include <chrono>

#include "cellfly/core/global/global_network.hpp"

namespace cellfly::core::global {

// The corner graph and its landmarks pay for themselves over many queries; one query is
// cheapest over the navigation mesh.
GlobalOptions GlobalPlanner::options_for(std::size_t queries) const {
  GlobalOptions options;
  if (search_) {
    options.search = *search_;
  } else if (queries <= 1) {
    options.search = GlobalOptions::Search::Intervals;
  }
  return options;
}

PlanResult GlobalPlanner::plan(const Scenario& scenario) {
  const auto t0 = std::chrono::steady_clock::now();
  const GlobalNetwork network(scenario, options_for(1));
  PlanResult result = network.query(scenario.start, scenario.goal);
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::vector<PlanResult> GlobalPlanner::plan_queries(const Scenario& scenario, const std::vector<Query>& queries) {
  const GlobalNetwork network(scenario, options_for(queries.size()));
  QueryWorkspace workspace(network);
  std::vector<PlanResult> out;
  out.reserve(queries.size());
  for (const Query& q : queries)
    out.push_back(network.query(q.start, q.goal, workspace));  // wall time: the query alone
  return out;
}

}  // namespace cellfly::core::global
