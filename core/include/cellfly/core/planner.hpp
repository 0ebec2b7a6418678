#pragma once

#include <string>
#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// Every method: parameters fixed at construction, one entry point.
class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Plans start -> goal. Infeasibility is a status; limits exceeded throw LimitError.
  virtual PlanResult plan(const Scenario& scenario) = 0;
  /// Plans each start -> goal pair of `queries` on the scenario's network (its own start and
  /// goal are ignored): result i answers queries[i] exactly as plan() would on the scenario
  /// with that start and goal. The default plans them one by one; methods that preprocess a
  /// network (global) do it once.
  virtual std::vector<PlanResult> plan_queries(const Scenario& scenario, const std::vector<Query>& queries);
};

}  // namespace cellfly::core
