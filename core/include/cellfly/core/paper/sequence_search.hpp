#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/paper/alternating_iteration.hpp"

namespace cellfly::core::paper {

struct SequenceSearchOptions {
  bool branch_and_bound = true;
  std::size_t max_sequences = 200000;    ///< cap on complete sequences evaluated
  std::size_t max_expansions = 2000000;  ///< cap on partial sequences generated
  AlternatingOptions iteration;
  /// Bound every partial sequence below by the exact shortest path in the union (the
  /// visibility method) and evaluate that path's own association sequence first: no sequence
  /// is shorter than the union's optimum, so the search stops once the incumbent reaches it.
  bool optimum_floor = true;
  /// Sequences evaluated first, as incumbents (those that are not simple U0 -> UF paths of the
  /// graph are skipped); they only prune, so pruned_bound stays a proved bound.
  std::vector<std::vector<int>> first_sequences;
};

struct EvaluatedSequence {
  std::vector<int> sequence;
  double length = 0.0;
  long iterations = 0;
  bool converged = true;
};

struct SequenceSearchResult {
  bool found = false;
  std::vector<int> best_sequence;
  AlternatingResult best;
  std::vector<EvaluatedSequence> evaluated;  ///< every complete sequence whose handovers were optimised
  long pruned = 0;                           ///< partial sequences dropped by the bound
  long expansions = 0;
  long total_iterations = 0;
  double floor = 0.0;  ///< the union optimum's lower bound on every sequence (0 without optimum_floor)
  /// The smallest proved prefix bound (dual bound with directed rounding, without the floor)
  /// over the partial sequences dropped by branch and bound, and the ones left open when it
  /// stopped; +inf when none was dropped (exhaustive search). Every simple sequence is either
  /// in `evaluated` or extends one of those, so min(pruned_bound, the evaluated sequences'
  /// proved lower bounds) is a proved lower bound over all sequences.
  double pruned_bound = std::numeric_limits<double>::infinity();
};

/// Candidate association sequences (simple U0 -> UF paths of the graph), each optimised by
/// the alternating iteration; the shortest wins. With branch_and_bound the search is
/// best-first on a proved lower bound of any completion (prefix_bound.hpp) and drops partial
/// sequences that cannot beat the best complete one: the answer equals the exhaustive one.
/// Throws LimitError when a cap is reached.
SequenceSearchResult search_sequences(const Scenario& scenario, const AssociationGraph& graph,
                                      const SequenceSearchOptions& options = {});

}  // namespace cellfly::core::paper
