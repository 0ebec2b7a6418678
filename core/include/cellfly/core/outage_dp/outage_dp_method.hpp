#pragma once

#include "cellfly/core/method_description.hpp"
#include "cellfly/core/outage_dp/outage_dp_planner.hpp"

namespace cellfly::core::outage_dp {

/// "outage-dp": the grid dynamic-programming baseline of the outage problem (docs/outage.md).
[[nodiscard]] MethodDescription outage_dp_method();

/// The options the parameters select (the limits come from the scenario).
[[nodiscard]] OutageDpOptions outage_dp_options(const MethodParameters& parameters);

}  // namespace cellfly::core::outage_dp
