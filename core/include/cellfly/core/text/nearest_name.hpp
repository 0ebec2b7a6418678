#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cellfly::core {

/// Optimal-string-alignment distance (insertions, deletions, substitutions and transpositions
/// of neighbours, each 1), compared case-insensitively.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` when it is a plausible misspelling: at distance at most
/// max(1, |word| / 3), or `word` a prefix of it; ties go to the first candidate.
[[nodiscard]] std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean \"X\"?)" for the nearest candidate, or "" when there is none.
[[nodiscard]] std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace cellfly::core
