#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cellfly/core/infeasibility_diagnosis.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// {"start": nearest or null, "goal": nearest or null, "bottleneck": gap or null, "outages":
/// [gap, ...], "note": text (only when not empty)}; nearest = {"station": id, "distance": m,
/// "point": [x, y]}, gap = {"distance": m, "from": id, "to": id, "from_point": [x, y],
/// "to_point": [x, y]}; every point also as "..._lonlat" for a lon/lat scenario.
nlohmann::json diagnosis_to_json(const InfeasibilityDiagnosis& diagnosis, const Scenario& scenario);

/// A line per finding ("start uncovered: ...", "least outage to connect: ..."), or "".
std::string diagnosis_text(const InfeasibilityDiagnosis& diagnosis, const Scenario& scenario);

}  // namespace cellfly::core
