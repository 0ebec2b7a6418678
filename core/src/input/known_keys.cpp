#include "cellfly/core/input/known_keys.hpp"

#include <algorithm>
#include <optional>

#include "cellfly/core/input/did_you_mean.hpp"

namespace cellfly::core {

namespace {

// A key from the file, quoted for a one-line message (control characters escaped, long keys cut).
std::string quoted_key(std::string_view key) {
  std::string out = "\"";
  for (const char c : key.substr(0, 60)) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[(static_cast<unsigned char>(c) >> 4) & 0xf];
      out += hex[static_cast<unsigned char>(c) & 0xf];
    } else {
      out += c;
    }
  }
  return out + (key.size() > 60 ? "...\"" : "\"");
}

}  // namespace

std::vector<std::string> unknown_keys(const nlohmann::json& object, std::string_view path, const KnownKeys& known) {
  std::vector<std::string> out;
  if (!object.is_object()) return out;
  for (const auto& item : object.items()) {
    const std::string& key = item.key();
    if (std::find(known.names.begin(), known.names.end(), key) != known.names.end()) continue;
    std::optional<std::string> meant;
    for (const auto& [other, name] : known.aliases) {
      if (other == key) meant = std::string(name);
    }
    if (!meant) meant = did_you_mean(key, known.names);
    const std::string name = quoted_key(key);
    std::string line = "unknown key " + name + " at ";
    line += path.empty() ? std::string("the top level") : std::string(path) + "." + name.substr(1, name.size() - 2);
    if (meant) line += " (did you mean \"" + *meant + "\"?)";
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace cellfly::core
