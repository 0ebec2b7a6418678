#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cellfly/verify/outage_verifier.hpp"

namespace cellfly::verify {

/// The `cellfly verify` JSON of an outage plan (docs/outage.md, "Verification"): the fields of
/// report_to_json that apply (method, verdict, planner_length, global_lower_bound, plan, one
/// entry of `sequences` with every solver's length, the rigorous bracket and the checks), and
/// the plan JSON's outage fields (`outages`, `outage_max_duration`, `outage_total_duration`,
/// `outage_limits`, `outage_limits_met`) for the pieces the verifier measured, with
/// `outage_pieces_within_max` per piece.
nlohmann::json outage_verification_to_json(const OutageVerification& v, const core::PlanResult& plan,
                                           const core::Scenario& scenario, const VerifyOptions& options = {});

/// The human summary: the solvers, the bracket, the verdict and what each column proves.
std::string outage_verification_table(const OutageVerification& v, const core::PlanResult& plan,
                                      const core::Scenario& scenario, const VerifyOptions& options = {});

}  // namespace cellfly::verify
