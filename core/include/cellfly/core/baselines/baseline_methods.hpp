#pragma once

#include "cellfly/core/method_description.hpp"

namespace cellfly::core::baselines {

/// "method1" and "method2": the baselines of Zhang, Zeng and Zhang (2019).
[[nodiscard]] MethodDescription method1_method();
[[nodiscard]] MethodDescription method2_method();

}  // namespace cellfly::core::baselines
