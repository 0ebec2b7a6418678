#pragma once

#include "cellfly/core/paper/sequence_search.hpp"
#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core::paper {

/// The paper method under positive outage limits (docs/outage.md, "The paper's iteration with
/// outage legs"): the sequence of the exact outage search (outage::search_outage_sequences,
/// with `options`' caps and branch and bound), then alternate_outage_pairs on it from the
/// centre-line start. The start and the goal must be covered.
PlanResult plan_paper_with_outage(const Scenario& scenario, const SequenceSearchOptions& options);

}  // namespace cellfly::core::paper
