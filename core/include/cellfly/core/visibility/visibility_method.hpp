#pragma once

#include "cellfly/core/method_description.hpp"

namespace cellfly::core::visibility {

/// "visibility": the reference exact optimum on the union's corners.
[[nodiscard]] MethodDescription visibility_method();

}  // namespace cellfly::core::visibility
