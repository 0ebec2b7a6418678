#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace cellfly::core {

/// What an input reader could use but did not understand (unknown keys), collected for the
/// caller to print; with Policy::Strict the first such thing is a ScenarioError instead.
/// The library never writes these to stderr itself.
class InputWarnings {
 public:
  enum class Policy { Warn, Strict };
  /// At most this many messages are kept; the rest are counted in one closing line.
  static constexpr std::size_t kMaxKept = 20;

  explicit InputWarnings(Policy policy = Policy::Warn) : policy_(policy) {}

  /// Records "SOURCE: MESSAGE", or throws ScenarioError with that text under Policy::Strict.
  void add(const std::string& source, const std::string& message);

  [[nodiscard]] Policy policy() const { return policy_; }
  [[nodiscard]] bool empty() const { return kept_.empty(); }
  /// The kept messages, then "... and N more warnings" when some were dropped.
  [[nodiscard]] std::vector<std::string> messages() const;

 private:
  Policy policy_;
  std::vector<std::string> kept_;
  std::size_t dropped_ = 0;
};

}  // namespace cellfly::core
