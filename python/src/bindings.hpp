#pragma once

#include <memory>
#include <optional>

#include <pybind11/pybind11.h>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::python {

/// cellfly.Scenario: a scenario shared, never copied, by the plans and networks made from it.
/// `mission` is false when it was built without start and goal (they then hold the first
/// station's position, and plan() refuses it).
struct ScenarioObject {
  std::shared_ptr<const core::Scenario> scenario;
  bool mission = true;
};

/// cellfly.Plan: one method's answer, and the scenario it answers (for station ids and the UAV's
/// speeds in to_dict()); `query` is the start -> goal pair of a GlobalNetwork query.
struct PlanObject {
  core::PlanResult result;
  std::shared_ptr<const core::Scenario> scenario;
  std::optional<core::Query> query;
};

/// A 2-vector from any sequence of two finite numbers; throws std::invalid_argument naming `what`.
core::Vec2 to_point(const pybind11::handle& value, const char* what);

void bind_scenario(pybind11::module_& m);
void bind_plan(pybind11::module_& m);
void bind_global_network(pybind11::module_& m);
void bind_verify(pybind11::module_& m);
void bind_campaign(pybind11::module_& m);

}  // namespace cellfly::python
