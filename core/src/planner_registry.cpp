#include "cellfly/core/planner_registry.hpp"

#include <stdexcept>

#include "cellfly/core/baselines/method1_planner.hpp"
#include "cellfly/core/baselines/method2_planner.hpp"
#include "cellfly/core/global/global_planner.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"

namespace cellfly::core {

std::vector<MethodInfo> method_list() {
  return {
      {"paper", "the paper's Algorithm 1 (Yang et al. 2021): sequence search with branch and bound, alternating handover iteration"},
      {"visibility", "reference exact optimum: visibility graph on the corners of the coverage union, A*"},
      {"method1", "baseline Method I of Zhang, Zeng and Zhang (2019): centre-distance Dijkstra picks one sequence, handovers optimised exactly"},
      {"method2", "baseline Method II of Zhang, Zeng and Zhang (2019): Q points per lens, joined when a disk contains both, Dijkstra"},
      {"global", "exact shortest path in the coverage at network scale: a corner graph with landmark bounds, or an any-angle interval search"},
  };
}

paper::SequenceSearchOptions paper_search_options(const MethodOptions& o) {
  paper::SequenceSearchOptions s;
  s.branch_and_bound = o.branch_and_bound;
  s.optimum_floor = o.optimum_floor;
  s.max_sequences = o.max_sequences;
  s.max_expansions = o.max_expansions;
  s.iteration = {o.tolerance, o.max_iterations};
  return s;
}

std::unique_ptr<Planner> make_planner(std::string_view name, const MethodOptions& o) {
  if (name == "paper") return std::make_unique<paper::PaperPlanner>(paper_search_options(o));
  if (name == "visibility") return std::make_unique<visibility::VisibilityPlanner>();
  if (name == "method1") return std::make_unique<baselines::Method1Planner>();
  if (name == "method2") {
    baselines::Method2Options m;
    m.quantisation = o.quantisation;
    return std::make_unique<baselines::Method2Planner>(m);
  }
  if (name == "global") {
    if (o.global_search == "auto") return std::make_unique<global::GlobalPlanner>();
    if (o.global_search == "intervals") return std::make_unique<global::GlobalPlanner>(global::GlobalOptions::Search::Intervals);
    if (o.global_search == "corners") return std::make_unique<global::GlobalPlanner>(global::GlobalOptions::Search::Corners);
    throw std::invalid_argument("unknown global search \"" + o.global_search + "\" (known: auto, intervals, corners)");
  }
  std::string known;
  for (const MethodInfo& m : method_list()) known += (known.empty() ? "" : ", ") + m.name;
  throw std::invalid_argument("unknown method \"" + std::string(name) + "\" (known: " + known + ")");
}

}  // namespace cellfly::core
