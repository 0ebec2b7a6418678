#pragma once

#include <nlohmann/json.hpp>

#include "cellfly/verify/verifier.hpp"

namespace cellfly::verify {

/// The `cellfly verify` JSON (docs/verification.md, "JSON report"): method, planner_length,
/// verdict, and per sequence: the exact feasibility decision (`feasible`, `exact`), the rigorous
/// bracket (`dual` y_1..y_N, `lower_bound` = LB(dual) rounded down, `upper_bound` the path's
/// length rounded up, `certified_gap`, also under `rigorous`), the numerical checks with their
/// tolerances (`checks`: Proposition 1, KKT, solver agreement), every solver's length and the
/// certificates ("pass" | "fail" with details).
nlohmann::json report_to_json(const VerificationReport& report, const core::Scenario& scenario,
                              const VerifyOptions& options = {});

/// A human table, one row per sequence, with exact, rigorous and numerical columns apart.
std::string report_table(const VerificationReport& report, const core::Scenario& scenario,
                         const VerifyOptions& options = {});

}  // namespace cellfly::verify
