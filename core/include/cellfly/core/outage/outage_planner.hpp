#pragma once

#include <string>
#include <vector>

#include "cellfly/core/outage/outage_search.hpp"
#include "cellfly/core/planner.hpp"

namespace cellfly::core::outage {

/// The outage limits of a scenario as lengths at its cruise speed: neither limit given is
/// zero tolerance (coverage only).
[[nodiscard]] OutageLengths outage_lengths(const Scenario& scenario);

/// The answer for a path x_0..x_M (outage_problem.hpp) of `sequence`: waypoints without the
/// repeated points of outages not taken, one handover per change of station at u_k, length,
/// time, and the pieces outside the union measured exactly (outage_pieces.hpp).
PlanResult outage_plan_result(const Scenario& scenario, const std::vector<int>& sequence, const std::vector<Vec2>& x,
                              const std::string& method);

/// The shortest start-goal path that may leave the coverage within the scenario's outage
/// limits (docs/outage.md): search_outage_sequences over the outage graph, each sequence
/// solved exactly; the answer's pieces outside the union measured exactly (outage_pieces.hpp).
/// The start and the goal must be covered.
class OutagePlanner final : public Planner {
 public:
  explicit OutagePlanner(OutageSearchOptions options = {}) : options_(options) {}
  [[nodiscard]] std::string name() const override { return "outage"; }
  PlanResult plan(const Scenario& scenario) override;

 private:
  OutageSearchOptions options_;
};

}  // namespace cellfly::core::outage
