#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "cellfly/verify/campaign/campaign_row.hpp"

namespace cellfly::verify {

/// The p-quantile (0 <= p <= 1) of sorted values by linear interpolation between closest
/// ranks (numpy's default): h = (n - 1) p, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
/// Throws std::invalid_argument on an empty input.
double quantile_sorted(const std::vector<double>& sorted, double p);

/// {count, min, median, p95, max} of the values, or null when there are none.
nlohmann::ordered_json distribution(std::vector<double> values);

/// {"methods": {name: stats}, "by_stations": [{"L": l, "methods": {name: stats}}, ...]} with
/// methods in `method_order` (others after, alphabetically) and L increasing; stats are rows,
/// feasible, infeasible, failed (status limit or error) and the distributions of gap,
/// certified_gap and time_s.
nlohmann::ordered_json summarise(const std::vector<CampaignRow>& rows, const std::vector<std::string>& method_order);

}  // namespace cellfly::verify
