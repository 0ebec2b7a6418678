#pragma once

#include <optional>

namespace cellfly::core {

/// How long the UAV may be out of coverage (the scenario's "outage" object, or the CLI's
/// --max-outage / --total-outage): each maximal outage at most max_duration_s, all of them
/// together at most total_duration_s. Unset: not limited by that measure; neither set: no
/// outage allowed.
struct OutageLimits {
  std::optional<double> max_duration_s;
  std::optional<double> total_duration_s;

  [[nodiscard]] bool any() const { return max_duration_s.has_value() || total_duration_s.has_value(); }
};

}  // namespace cellfly::core
