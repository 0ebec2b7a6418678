#include "cellfly/core/text/nearest_name.hpp"

namespace cellfly::core {

std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& candidates) {
  std::vector<std::string_view> views;
  for (const std::string& c : candidates) {
    if (c == word) return std::nullopt;  // not a misspelling
    views.push_back(c);
  }
  return did_you_mean(word, views);
}

std::string did_you_mean_text(std::string_view word, const std::vector<std::string>& candidates) {
  const std::optional<std::string> n = nearest_name(word, candidates);
  return n ? " (did you mean \"" + *n + "\"?)" : "";
}

}  // namespace cellfly::core
