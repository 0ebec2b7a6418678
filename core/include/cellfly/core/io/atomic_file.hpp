#pragma once

#include <filesystem>
#include <string_view>

namespace cellfly::core {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so that a
/// failure never leaves a half-written output. Creates missing parent folders.
/// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace cellfly::core
