#pragma once

#include <memory>
#include <string_view>

#include "cellfly/core/method_description.hpp"
#include "cellfly/core/paper/paper_method.hpp"
#include "cellfly/core/planner.hpp"

namespace cellfly::core {

/// The planner of the method called `name` (see method_descriptions()), built with its
/// parameters from `parameters`; throws std::invalid_argument for an unknown method.
[[nodiscard]] std::unique_ptr<Planner> make_planner(std::string_view name, const MethodParameters& parameters = {});

}  // namespace cellfly::core
