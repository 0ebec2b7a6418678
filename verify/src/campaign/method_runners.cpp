#include "cellfly/verify/campaign/method_runners.hpp"

#include <stdexcept>

namespace cellfly::verify {

MethodRunners MethodRunners::standard(const core::MethodOptions& options) {
  MethodRunners runners;
  for (const core::MethodInfo& m : core::method_list()) {
    runners.add(m.name, [name = m.name, options](const core::Scenario& sc) {
      return MethodRun{core::make_planner(name, options)->plan(sc), std::nullopt};
    });
  }
  // The verify layer's methods plug in here, e.g. the exact per-sequence optimum:
  //   runners.add("nlp", [options](const core::Scenario& sc) { ... return MethodRun{result, gap}; });
  // A runner that certifies its answer returns the certified relative gap in MethodRun.
  return runners;
}

void MethodRunners::add(const std::string& name, MethodRunner runner) {
  if (runners_.find(name) == runners_.end()) order_.push_back(name);
  runners_[name] = std::move(runner);
}

bool MethodRunners::contains(std::string_view name) const { return runners_.find(name) != runners_.end(); }

const MethodRunner& MethodRunners::at(std::string_view name) const {
  const auto it = runners_.find(name);
  if (it == runners_.end()) require({std::string(name)});
  return it->second;
}

std::vector<std::string> MethodRunners::names() const { return order_; }

void MethodRunners::require(const std::vector<std::string>& names) const {
  std::string unknown;
  for (const std::string& n : names) {
    if (!contains(n)) unknown += (unknown.empty() ? "\"" : ", \"") + n + "\"";
  }
  if (unknown.empty()) return;
  std::string known;
  for (const std::string& n : order_) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown method " + unknown + " (known: " + known + ")");
}

}  // namespace cellfly::verify
