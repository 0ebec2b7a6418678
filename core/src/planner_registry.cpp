#include "cellfly/core/planner_registry.hpp"

#include <stdexcept>

#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"

namespace cellfly::core {

std::vector<MethodInfo> method_list() {
  return {
      {"paper", "the seed's Algorithm 1: sequence search with branch and bound, alternating handover iteration"},
      {"visibility", "reference exact optimum: visibility graph on the corners of the coverage union, A*"},
  };
}

std::unique_ptr<Planner> make_planner(std::string_view name, const MethodOptions& o) {
  if (name == "paper") {
    paper::SequenceSearchOptions s;
    s.branch_and_bound = o.branch_and_bound;
    s.max_sequences = o.max_sequences;
    s.max_expansions = o.max_expansions;
    s.iteration = {o.tolerance, o.max_iterations};
    return std::make_unique<paper::PaperPlanner>(s);
  }
  if (name == "visibility") return std::make_unique<visibility::VisibilityPlanner>();
  std::string known;
  for (const MethodInfo& m : method_list()) known += (known.empty() ? "" : ", ") + m.name;
  throw std::invalid_argument("unknown method \"" + std::string(name) + "\" (known: " + known + ")");
}

}  // namespace cellfly::core
