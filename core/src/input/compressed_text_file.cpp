#include "compressed_text_file.hpp"

#include <cstdio>
#include <fstream>

#include <zlib.h>

#include "cellfly/core/scenario_error.hpp"

namespace cellfly::core {

namespace {

constexpr std::size_t kChunk = 1u << 20;

bool starts_with_gzip_magic(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  return in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

}  // namespace

struct CompressedTextFile::Source {
  std::ifstream plain;
  gzFile gz = nullptr;
  ~Source() {
    if (gz != nullptr) gzclose(gz);
  }
};

CompressedTextFile::CompressedTextFile(const std::filesystem::path& path)
    : source_(std::make_unique<Source>()), name_(path.string()) {
  std::error_code ec;
  if (path.empty()) throw ScenarioError("no input file given (empty path)");
  if (!std::filesystem::exists(path, ec)) throw ScenarioError(name_ + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw ScenarioError(name_ + ": is a directory, not a file");
  compressed_ = starts_with_gzip_magic(path);
  if (compressed_) {
    source_->gz = gzopen(name_.c_str(), "rb");
    if (source_->gz == nullptr) throw ScenarioError(name_ + ": cannot be read (permission denied?)");
    gzbuffer(source_->gz, kChunk);
  } else {
    source_->plain.open(path, std::ios::binary);
    if (!source_->plain) throw ScenarioError(name_ + ": cannot be read (permission denied?)");
  }
}

CompressedTextFile::~CompressedTextFile() = default;

namespace {

// zlib's reason without the file name it puts in front.
std::string gzip_reason(gzFile gz, const std::string& name) {
  int code = 0;
  const char* why = gzerror(gz, &code);
  std::string text = why != nullptr ? why : "zlib error";
  if (text.starts_with(name + ": ")) text.erase(0, name.size() + 2);
  return text;
}

}  // namespace

std::size_t CompressedTextFile::fill() {
  const std::size_t old = buffer_.size();
  buffer_.resize(old + kChunk);
  std::size_t got = 0;
  if (compressed_) {
    const int n = gzread(source_->gz, buffer_.data() + old, static_cast<unsigned>(kChunk));
    if (n < 0) throw ScenarioError(name_ + ": not a valid gzip stream (" + gzip_reason(source_->gz, name_) + ")");
    got = static_cast<std::size_t>(n);
    // gzread stops without an error at a cut-off stream; gzerror then says so.
    if (n == 0) {
      int code = 0;
      (void)gzerror(source_->gz, &code);
      if (code != Z_OK && code != Z_STREAM_END) {
        throw ScenarioError(name_ + ": not a valid gzip stream (" + gzip_reason(source_->gz, name_) + ")");
      }
    }
  } else {
    source_->plain.read(buffer_.data() + old, static_cast<std::streamsize>(kChunk));
    if (source_->plain.bad()) throw ScenarioError(name_ + ": read error");
    got = static_cast<std::size_t>(source_->plain.gcount());
  }
  buffer_.resize(old + got);
  return got;
}

bool CompressedTextFile::next_line(std::string_view& line) {
  for (;;) {
    const std::size_t newline = buffer_.find('\n', begin_);
    if (newline != std::string::npos) {
      std::size_t end = newline;
      if (end > begin_ && buffer_[end - 1] == '\r') --end;
      line = std::string_view(buffer_).substr(begin_, end - begin_);
      begin_ = newline + 1;
      return true;
    }
    if (ended_) {
      if (begin_ >= buffer_.size()) return false;
      std::size_t end = buffer_.size();
      if (buffer_[end - 1] == '\r') --end;
      line = std::string_view(buffer_).substr(begin_, end - begin_);
      begin_ = buffer_.size();
      return true;
    }
    buffer_.erase(0, begin_);
    begin_ = 0;
    if (fill() == 0) ended_ = true;
  }
}

}  // namespace cellfly::core
