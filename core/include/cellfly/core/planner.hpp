#pragma once

#include <string>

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
};

}  // namespace cellfly::core
