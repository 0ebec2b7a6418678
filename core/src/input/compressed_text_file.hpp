#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace cellfly::core {

/// A text file read line by line, plain or gzip-compressed (told apart by the gzip magic bytes
/// 1f 8b, not by the name; zlib inflates). Throws ScenarioError "FILE: what is wrong" when the
/// file cannot be opened or a compressed stream is corrupt or truncated.
class CompressedTextFile {
 public:
  explicit CompressedTextFile(const std::filesystem::path& path);
  ~CompressedTextFile();
  CompressedTextFile(const CompressedTextFile&) = delete;
  CompressedTextFile& operator=(const CompressedTextFile&) = delete;

  /// The next line without its "\n" (and "\r"), valid until the next call; false at the end.
  bool next_line(std::string_view& line);
  [[nodiscard]] bool compressed() const { return compressed_; }

 private:
  // Appends up to `capacity` bytes to the buffer; 0 at the end.
  std::size_t fill();

  struct Source;
  std::unique_ptr<Source> source_;
  std::string name_;
  bool compressed_ = false;
  std::string buffer_;
  std::size_t begin_ = 0;  // first unread byte of buffer_
  bool ended_ = false;
};

}  // namespace cellfly::core
