#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cellfly/core/input/did_you_mean.hpp"

namespace cellfly::core {

/// The candidate a misspelt `word` most likely meant (core::did_you_mean's rule), or nothing;
/// nothing too when `word` is itself a candidate.
[[nodiscard]] std::optional<std::string> nearest_name(std::string_view word,
                                                      const std::vector<std::string>& candidates);

/// " (did you mean \"X\"?)" for the nearest candidate, or "" when there is none.
[[nodiscard]] std::string did_you_mean_text(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace cellfly::core
