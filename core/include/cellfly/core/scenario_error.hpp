#pragma once

#include <stdexcept>
#include <string>

namespace cellfly::core {

/// Bad input at the loader boundary: the message names the source and what is wrong.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A request the chosen method cannot serve within its limits (enumeration cap, memory).
class LimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cellfly::core
