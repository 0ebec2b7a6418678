#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::verify {

/// What one method reports on one instance.
struct MethodRun {
  core::PlanResult result;
  std::optional<double> certified_gap;  ///< a relative optimality gap certified by the method, if any
};

/// Runs one method on one scenario. Called from several threads at once: it must not share
/// mutable state between calls (build the planner inside). Throws core::LimitError when the
/// method's limits are exceeded (recorded as status "limit").
using MethodRunner = std::function<MethodRun(const core::Scenario&)>;

/// The methods a campaign can run, by name.
class MethodRunners {
 public:
  /// Every method of core::method_descriptions(), each with its parameters from `options`, plus
  /// the verify layer's methods (see the .cpp: where "nlp" plugs in).
  static MethodRunners standard(const core::MethodParameters& options);

  /// Adds or replaces a method.
  void add(const std::string& name, MethodRunner runner);
  [[nodiscard]] bool contains(std::string_view name) const;
  /// Throws std::invalid_argument naming the known methods if `name` is not one.
  [[nodiscard]] const MethodRunner& at(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> names() const;  ///< in the order added
  /// Throws std::invalid_argument listing every unknown name and the known ones.
  void require(const std::vector<std::string>& names) const;

 private:
  std::vector<std::string> order_;
  std::map<std::string, MethodRunner, std::less<>> runners_;
};

}  // namespace cellfly::verify
