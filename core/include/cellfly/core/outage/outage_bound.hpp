#pragma once

#include <vector>

#include "cellfly/core/outage/outage_problem.hpp"

namespace cellfly::core::outage {

/// The dual lower bound of docs/math.md section 11 "Outage-tolerant paths" for any y_1..y_M, one
/// vector per leg (M = 2N - 1), evaluated with directed rounding (interval arithmetic under
/// upward rounding): no path of the problem is shorter. Valid for every finite y, also when
/// the goal is outside the last disk. -inf for non-finite input.
double outage_lower_bound(const OutageSequenceProblem& problem, const std::vector<Vec2>& y);

}  // namespace cellfly::core::outage
