#pragma once

#include "cellfly/core/paper/sequence_search.hpp"
#include "cellfly/core/planner.hpp"

namespace cellfly::core::paper {

/// The paper's planner (Yang et al. 2021, Algorithm 1): feasibility by BFS, sequence search, alternating
/// handover iteration, shortest candidate.
class PaperPlanner final : public Planner {
 public:
  explicit PaperPlanner(SequenceSearchOptions options = {}) : options_(options) {}
  [[nodiscard]] std::string name() const override { return "paper"; }
  PlanResult plan(const Scenario& scenario) override;
  /// The full search record of the last plan (every sequence evaluated), for verification.
  [[nodiscard]] const SequenceSearchResult& last_search() const { return last_search_; }

 private:
  SequenceSearchOptions options_;
  SequenceSearchResult last_search_;
};

}  // namespace cellfly::core::paper
