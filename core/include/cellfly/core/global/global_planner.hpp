#pragma once

#include "cellfly/core/planner.hpp"

namespace cellfly::core::global {

/// The `global` method as a Planner: preprocesses the scenario's network (GlobalNetwork) and
/// answers its one query. For many queries on one network use GlobalNetwork directly.
class GlobalPlanner final : public Planner {
 public:
  [[nodiscard]] std::string name() const override { return "global"; }
  PlanResult plan(const Scenario& scenario) override;
};

}  // namespace cellfly::core::global
