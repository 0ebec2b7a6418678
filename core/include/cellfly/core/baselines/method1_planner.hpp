#pragma once

#include <vector>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/planner.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"

namespace cellfly::core::baselines {

struct Method1Options {
  sequence_exact::SequenceExactOptions exact;
};

/// The association sequence Method I picks: Dijkstra from U0 to UF on the graph of docs/math.md
/// section 2 "Association sequences", each edge weighted by the distance between its vertices' points (start,
/// station centres, goal). Empty when start and goal are not connected.
std::vector<int> method1_sequence(const Scenario& scenario, const AssociationGraph& graph);

/// Method I of Zhang, Zeng and Zhang 2019 ([36], the paper's baseline): one sequence
/// from the centre-distance Dijkstra, whose handover points are then optimised exactly
/// (sequence_exact::solve_sequence_exactly). Never shorter than the optimum; longer
/// whenever the centre distances favour a sequence other than the best one.
class Method1Planner final : public Planner {
 public:
  explicit Method1Planner(Method1Options options = {}) : options_(options) {}
  [[nodiscard]] std::string name() const override { return "method1"; }
  PlanResult plan(const Scenario& scenario) override;

 private:
  Method1Options options_;
};

}  // namespace cellfly::core::baselines
