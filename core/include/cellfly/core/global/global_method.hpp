#pragma once

#include "cellfly/core/method_description.hpp"

namespace cellfly::core::global {

/// "global": the exact shortest path at network scale.
[[nodiscard]] MethodDescription global_method();

}  // namespace cellfly::core::global
