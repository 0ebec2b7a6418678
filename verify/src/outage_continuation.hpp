#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cellfly/verify/outage_nlp.hpp"
#include "outage_chain.hpp"

namespace cellfly::verify::detail {

/// One solve of an outage chain at a fixed eps by some NLP solver.
struct OutageStage {
  std::vector<double> x;
  bool ok = false;
  std::string status;
  long iterations = 0;
};
using OutageStageSolver =
    std::function<OutageStage(const OutageChain& chain, const std::vector<double>& x0, double eps, bool near_optimal)>;

/// The stages of OutageNlpSettings (smoothed schedule, merged polish) with `solve`, and the
/// zero-tolerance case by `coverage_only` (P3(B)). The answer as a SequenceSolution named
/// `solver` (points x_0..x_M).
SequenceSolution solve_outage_by_continuation(
    const core::outage::OutageSequenceProblem& problem, const std::vector<Vec2>* warm_start,
    const OutageNlpSettings& settings, const OutageStageSolver& solve,
    const std::function<SequenceSolution(const core::SequenceProblem&)>& coverage_only, const std::string& solver);

}  // namespace cellfly::verify::detail
