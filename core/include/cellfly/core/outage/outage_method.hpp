#pragma once

#include "cellfly/core/method_description.hpp"
#include "cellfly/core/outage/outage_search.hpp"

namespace cellfly::core::outage {

/// "outage": the exact outage-tolerant shortest path (docs/outage.md).
[[nodiscard]] MethodDescription outage_method();

/// The search options the parameters select (the limits come from the scenario).
[[nodiscard]] OutageSearchOptions outage_search_options(const MethodParameters& parameters);

}  // namespace cellfly::core::outage
