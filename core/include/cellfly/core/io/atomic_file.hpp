#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace cellfly::core {

/// An output that cannot be written (no such folder, not writable, disk full): a problem of
/// the command line, not of the program. The message names the path.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so that a
/// failure never leaves a half-written output. Creates missing parent folders.
/// Throws OutputError naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace cellfly::core
