#include "cellfly/verify/campaign/method_runners.hpp"

#include <stdexcept>

#include "cellfly/core/path_result.hpp"
#include "cellfly/verify/verifier.hpp"

namespace cellfly::verify {

MethodRunners MethodRunners::standard(const core::MethodParameters& options) {
  MethodRunners runners;
  for (const core::MethodDescription& m : core::method_descriptions()) {
    runners.add(m.name, [&m, options](const core::Scenario& sc) {
      return MethodRun{m.make(options)->plan(sc), std::nullopt};
    });
  }
  // "nlp": the exact optimum of the sequence the paper method chose; its certified gap is the
  // paper method's proved relative gap on that sequence ((upper - lower) / upper of the rigorous bracket).
  runners.add("nlp", [options](const core::Scenario& sc) {
    const core::paper::SequenceSearchOptions search = core::paper::paper_search_options(options);
    VerifyOptions verify_options;
    verify_options.max_sequences = 1;
    const VerificationReport report = verify_scenario(sc, search, verify_options);
    core::PlanResult result = report.plan;
    result.method = "nlp";
    if (!result.feasible() || report.sequences.empty()) return MethodRun{result, std::nullopt};
    const SequenceVerification& v = report.sequences.front();
    if (!v.solutions.empty() && v.solutions.front().points.size() == v.sequence.size() + 1) {
      core::fill_path(result, sc, v.sequence, v.solutions.front().points);
    }
    result.stats.wall_time_s = report.wall_time_s;
    return MethodRun{result, v.relative_gap};
  });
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
