#pragma once

#include <nlohmann/json.hpp>

#include "cellfly/verify/verifier.hpp"

namespace cellfly::verify {

/// The `cellfly verify` JSON: planner_length, verdict, and per sequence its lengths from every
/// solver, lower_bound, certified_gap and the certificates ("pass" | "fail" with details).
nlohmann::json report_to_json(const VerificationReport& report, const core::Scenario& scenario);

/// A human table, one row per sequence.
std::string report_table(const VerificationReport& report, const core::Scenario& scenario);

}  // namespace cellfly::verify
