#include "cellfly/core/planner_registry.hpp"

#include <stdexcept>

#include "cellfly/core/baselines/baseline_methods.hpp"
#include "cellfly/core/global/global_method.hpp"
#include "cellfly/core/outage/outage_method.hpp"
#include "cellfly/core/outage_dp/outage_dp_method.hpp"
#include "cellfly/core/paper/paper_method.hpp"
#include "cellfly/core/text/nearest_name.hpp"
#include "cellfly/core/visibility/visibility_method.hpp"

namespace cellfly::core {

namespace {

// A method's parameter of the same name as another's must be the same parameter.
bool same_parameter(const ParameterSpec& a, const ParameterSpec& b) {
  return a.kind == b.kind && a.default_value == b.default_value && a.cli_flag() == b.cli_flag() && a.lower == b.lower &&
         a.lower_open == b.lower_open && a.upper == b.upper && a.choices == b.choices;
}

std::vector<ParameterSpec> collect_parameters(const std::vector<MethodDescription>& methods) {
  std::vector<ParameterSpec> all;
  for (const MethodDescription& m : methods) {
    for (const ParameterSpec& p : m.parameters) {
      bool seen = false;
      for (const ParameterSpec& q : all) {
        if (q.name != p.name) continue;
        if (!same_parameter(p, q))
          throw std::logic_error("method parameter " + p.name + " is described twice, differently");
        seen = true;
      }
      if (!seen) all.push_back(p);
    }
  }
  return all;
}

}  // namespace

// The one registration of each method.
const std::vector<MethodDescription>& method_descriptions() {
  static const std::vector<MethodDescription> methods = {
      paper::paper_method(),         visibility::visibility_method(), baselines::method1_method(),
      baselines::method2_method(),   global::global_method(),         outage::outage_method(),
      outage_dp::outage_dp_method(),
  };
  return methods;
}

const std::vector<ParameterSpec>& all_parameters() {
  static const std::vector<ParameterSpec> all = collect_parameters(method_descriptions());
  return all;
}

const ParameterSpec* find_parameter(std::string_view name) {
  for (const ParameterSpec& p : all_parameters()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const ParameterSpec* MethodDescription::parameter(std::string_view wanted) const {
  for (const ParameterSpec& p : parameters) {
    if (p.name == wanted) return &p;
  }
  return nullptr;
}

const MethodDescription& method_description(std::string_view name) {
  std::vector<std::string> names;
  for (const MethodDescription& m : method_descriptions()) {
    if (m.name == name) return m;
    names.push_back(m.name);
  }
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown method \"" + std::string(name) + "\"" + did_you_mean_text(name, names) +
                              " (known: " + known + ")");
}

std::unique_ptr<Planner> make_planner(std::string_view name, const MethodParameters& parameters) {
  return method_description(name).make(parameters);
}

}  // namespace cellfly::core
