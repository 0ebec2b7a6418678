#include "cellfly/core/input/input_warnings.hpp"

#include "cellfly/core/scenario_error.hpp"

namespace cellfly::core {

void InputWarnings::add(const std::string& source, const std::string& message) {
  std::string line = source.empty() ? message : source + ": " + message;
  if (policy_ == Policy::Strict) throw ScenarioError(line);
  if (kept_.size() < kMaxKept) {
    kept_.push_back(std::move(line));
  } else {
    ++dropped_;
  }
}

std::vector<std::string> InputWarnings::messages() const {
  std::vector<std::string> out = kept_;
  if (dropped_ > 0) out.push_back("... and " + std::to_string(dropped_) + " more warnings");
  return out;
}

}  // namespace cellfly::core
