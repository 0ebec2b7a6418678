#include "cellfly/core/visibility/visibility_method.hpp"

#include "cellfly/core/visibility/visibility_planner.hpp"

namespace cellfly::core::visibility {

MethodDescription visibility_method() {
  MethodDescription m;
  m.name = "visibility";
  m.summary = "reference exact optimum: visibility graph on the corners of the coverage union, A*";
  m.make = [](const MethodParameters&) { return std::make_unique<VisibilityPlanner>(); };
  return m;
}

}  // namespace cellfly::core::visibility
