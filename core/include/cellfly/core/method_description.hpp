#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cellfly/core/method_parameters.hpp"
#include "cellfly/core/planner.hpp"

namespace cellfly::core {

/// Everything the project knows about a method by name: what it is, its parameters, and how to
/// build it. Each method's folder describes it once (e.g. core/src/paper/paper_method.cpp); the
/// registry, the CLI flags, the campaign reader, the Python keywords and the table in
/// docs/methods.md are made from these descriptions.
struct MethodDescription {
  std::string name;
  std::string summary;
  std::vector<ParameterSpec> parameters;
  /// Builds the planner; reads only this method's parameters from the set.
  std::function<std::unique_ptr<Planner>(const MethodParameters&)> make;

  [[nodiscard]] const ParameterSpec* parameter(std::string_view name) const;
};

/// Every method, in a fixed order (the order of the docs and of `cellfly methods`).
[[nodiscard]] const std::vector<MethodDescription>& method_descriptions();

/// The method called `name`; throws std::invalid_argument naming the known methods, with a
/// "did you mean" for a near miss.
[[nodiscard]] const MethodDescription& method_description(std::string_view name);

/// The parameters of every method, each name once (methods that share a parameter share its
/// description), in the order the methods list them.
[[nodiscard]] const std::vector<ParameterSpec>& all_parameters();

/// The description of the parameter `name` of any method, or nullptr.
[[nodiscard]] const ParameterSpec* find_parameter(std::string_view name);

}  // namespace cellfly::core
