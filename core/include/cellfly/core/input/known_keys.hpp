#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace cellfly::core {

/// The keys a reader understands in one JSON object, and other spellings users write for
/// them ({"vmax", "max_speed"}) that edit distance would not find.
struct KnownKeys {
  std::span<const std::string_view> names;
  std::span<const std::pair<std::string_view, std::string_view>> aliases{};
};

/// One message per key of `object` that is not in `known`, in the object's order:
/// `unknown key "vmax" at uav.vmax (did you mean "max_speed"?)`, or `... at the top level` when
/// `path` is empty. The suggestion is the alias, else did_you_mean over the names.
[[nodiscard]] std::vector<std::string> unknown_keys(const nlohmann::json& object, std::string_view path,
                                                    const KnownKeys& known);

}  // namespace cellfly::core
