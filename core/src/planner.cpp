#include "cellfly/core/planner.hpp"

namespace cellfly::core {

std::vector<PlanResult> Planner::plan_queries(const Scenario& scenario, const std::vector<Query>& queries) {
  Scenario one = scenario;
  one.queries.clear();
  std::vector<PlanResult> out;
  out.reserve(queries.size());
  for (const Query& q : queries) {
    one.start = q.start;
    one.goal = q.goal;
    out.push_back(plan(one));
  }
  return out;
}

}  // namespace cellfly::core
