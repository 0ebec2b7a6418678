#include "cellfly/core/global/global_method.hpp"

#include "cellfly/core/global/global_planner.hpp"

namespace cellfly::core::global {

MethodDescription global_method() {
  MethodDescription m;
  m.name = "global";
  m.summary =
      "exact shortest path in the coverage at network scale: a corner graph with landmark bounds, or an "
      "any-angle interval search";
  m.parameters = {
      ParameterSpec::choice(
          "global_search", "auto", {"auto", "intervals", "corners"},
          "the search: auto takes the navigation mesh for one query and decides by the network for several"),
  };
  m.make = [](const MethodParameters& p) -> std::unique_ptr<Planner> {
    const std::string& search = p.choice("global_search");
    if (search == "intervals") return std::make_unique<GlobalPlanner>(GlobalOptions::Search::Intervals);
    if (search == "corners") return std::make_unique<GlobalPlanner>(GlobalOptions::Search::Corners);
    return std::make_unique<GlobalPlanner>();
  };
  return m;
}

}  // namespace cellfly::core::global
