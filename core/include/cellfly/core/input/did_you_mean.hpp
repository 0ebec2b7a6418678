#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace cellfly::core {

/// Edit distance with adjacent transpositions (optimal string alignment), case-insensitive:
/// "raduis" -> "radius" is 1.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate a misspelt `word` most likely meant: the nearest by edit_distance when it is
/// at most max(1, (length + 2) / 4) of the longer of the two, or the shortest candidate that
/// starts with `word` (3 characters or more: "snr_min" -> "snr_min_db"). Nothing when no
/// candidate is near.
[[nodiscard]] std::optional<std::string> did_you_mean(std::string_view word,
                                                      std::span<const std::string_view> candidates);

}  // namespace cellfly::core
