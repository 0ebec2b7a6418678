#include "cellfly/core/baselines/baseline_methods.hpp"

#include <limits>

#include "cellfly/core/baselines/method1_planner.hpp"
#include "cellfly/core/baselines/method2_planner.hpp"

namespace cellfly::core::baselines {

MethodDescription method1_method() {
  MethodDescription m;
  m.name = "method1";
  m.summary =
      "baseline Method I of Zhang, Zeng and Zhang (2019): centre-distance Dijkstra picks one sequence, "
      "handovers optimised exactly";
  m.make = [](const MethodParameters&) { return std::make_unique<Method1Planner>(); };
  return m;
}

MethodDescription method2_method() {
  const Method2Options d;
  MethodDescription m;
  m.name = "method2";
  m.summary =
      "baseline Method II of Zhang, Zeng and Zhang (2019): Q points per lens, joined when a disk contains "
      "both, Dijkstra";
  m.parameters = {
      ParameterSpec::count("quantisation", d.quantisation, "quantisation points per handover region (Q)")
          .at_least(1)
          .at_most(std::numeric_limits<int>::max())
          .with_flag("q"),
  };
  m.make = [](const MethodParameters& p) {
    Method2Options o;
    o.quantisation = static_cast<int>(p.count("quantisation"));
    return std::make_unique<Method2Planner>(o);
  };
  return m;
}

}  // namespace cellfly::core::baselines
