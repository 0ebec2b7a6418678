#include "cellfly/core/outage/outage_problem.hpp"

namespace cellfly::core::outage {

OutageSequenceProblem make_outage_problem(const Scenario& scenario, const std::vector<int>& sequence,
                                          const OutageLengths& limits) {
  OutageSequenceProblem p;
  p.start = scenario.start;
  p.goal = scenario.goal;
  p.limits = limits;
  for (int s : sequence) p.disks.push_back(scenario.disk(static_cast<std::size_t>(s)));
  return p;
}

}  // namespace cellfly::core::outage
