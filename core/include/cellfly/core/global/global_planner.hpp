#pragma once

#include "cellfly/core/planner.hpp"

namespace cellfly::core::global {

/// The `global` method as a Planner: preprocesses the scenario's network (GlobalNetwork) and
/// answers its one query; plan_queries preprocesses once for all its queries. One query is
/// searched over the navigation mesh (the corner graph would not pay for its build); several
/// get the automatic choice (GlobalOptions). For queries arriving one at a time, keep a
/// GlobalNetwork.
class GlobalPlanner final : public Planner {
 public:
  [[nodiscard]] std::string name() const override { return "global"; }
  PlanResult plan(const Scenario& scenario) override;
  std::vector<PlanResult> plan_queries(const Scenario& scenario, const std::vector<Query>& queries) override;
};

}  // namespace cellfly::core::global
