#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace cellfly::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh temporary folder, removed when the object goes.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("cellfly-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path write(const std::string& name, const std::string& content) const {
    const auto p = path_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }

 private:
  std::filesystem::path path_;
};

/// Runs the built cellfly with `args` (a shell-quoted string), capturing stdout, stderr and
/// the exit code; `prefix` goes before the program (as "env -u NAME").
inline CommandResult run_cellfly(const std::string& args, const std::string& prefix = "") {
  static const TempDir scratch;
  static int counter = 0;
  const auto out_path = scratch.path() / ("out" + std::to_string(counter) + ".txt");
  const auto err_path = scratch.path() / ("err" + std::to_string(counter++) + ".txt");
  const std::string cmd = prefix + " '" + CELLFLY_EXE + "' " + args + " > '" + out_path.string() + "' 2> '" +
                          err_path.string() + "' < /dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  return r;
}

inline std::string source_path(const std::string& relative) { return std::string(CELLFLY_SOURCE_DIR) + "/" + relative; }

}  // namespace cellfly::test
