#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::core {

SequenceProblem make_sequence_problem(const Scenario& scenario, const std::vector<int>& sequence) {
  SequenceProblem p;
  p.start = scenario.start;
  p.goal = scenario.goal;
  p.disks.reserve(sequence.size());
  for (int b : sequence) p.disks.push_back(scenario.disk(static_cast<std::size_t>(b)));
  return p;
}

double polyline_length(const std::vector<Vec2>& points) {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += (points[i] - points[i - 1]).norm();
  return total;
}

}  // namespace cellfly::core
