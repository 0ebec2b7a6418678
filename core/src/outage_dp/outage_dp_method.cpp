#include "cellfly/core/outage_dp/outage_dp_method.hpp"

#include <string>

namespace cellfly::core::outage_dp {

MethodDescription outage_dp_method() {
  const OutageDpOptions d;
  MethodDescription m;
  m.name = "outage-dp";
  m.summary =
      "baseline of Bulut and Guvenc (2018): grid dynamic programming over (grid point, outage used so far) "
      "within the scenario's outage limits";
  m.parameters = {
      ParameterSpec::real("grid", d.grid, "grid step of the outage-dp baseline, metres").above(0.0),
      ParameterSpec::choice("neighbours", std::to_string(d.neighbours), {"8", "16"},
                            "moves from a grid point: the 8 nearest, or those and the 8 knight moves"),
  };
  m.make = [](const MethodParameters& p) { return std::make_unique<OutageDpPlanner>(outage_dp_options(p)); };
  return m;
}

OutageDpOptions outage_dp_options(const MethodParameters& p) {
  OutageDpOptions o;
  o.grid = p.real("grid");
  o.neighbours = std::stoi(p.choice("neighbours"));
  return o;
}

}  // namespace cellfly::core::outage_dp
