#pragma once

#include <optional>

#include "cellfly/core/global/global_network.hpp"
#include "cellfly/core/planner.hpp"

namespace cellfly::core::global {

/// The `global` method as a Planner: preprocesses the scenario's network (GlobalNetwork) and
/// answers its one query; plan_queries preprocesses once for all its queries. One query is
/// searched over the navigation mesh (the corner graph would not pay for its build); several
/// get the automatic choice (GlobalOptions). For queries arriving one at a time, keep a
/// GlobalNetwork and a QueryWorkspace.
class GlobalPlanner final : public Planner {
 public:
  GlobalPlanner() = default;
  /// Every plan with this search.
  explicit GlobalPlanner(GlobalOptions::Search search) : search_(search) {}
  [[nodiscard]] std::string name() const override { return "global"; }
  PlanResult plan(const Scenario& scenario) override;
  std::vector<PlanResult> plan_queries(const Scenario& scenario, const std::vector<Query>& queries) override;

 private:
  std::optional<GlobalOptions::Search> search_;  // none: chosen by the number of queries
  [[nodiscard]] GlobalOptions options_for(std::size_t queries) const;
};

}  // namespace cellfly::core::global
