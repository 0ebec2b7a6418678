#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "cellfly/core/outage/outage_solver.hpp"

namespace cellfly::core::outage {

struct OutageSearchOptions {
  OutageLengths limits;
  bool branch_and_bound = true;          ///< off: every simple sequence of the graph is solved
  std::size_t max_sequences = 200000;    ///< cap on complete sequences solved
  std::size_t max_expansions = 2000000;  ///< cap on partial sequences generated
  double gap_tolerance = 1e-9;           ///< per-sequence certification (outage_solver.hpp)
};

struct OutageSearchResult {
  bool found = false;
  std::vector<int> sequence;  ///< 0-based station indices
  OutageOptimum best;
  long evaluated = 0;   ///< complete sequences solved
  long pruned = 0;      ///< partial sequences dropped by their bound
  long expansions = 0;  ///< partial sequences generated
  long skipped = 0;     ///< complete sequences without a strictly feasible point (a gap equal to a limit)
  /// The smallest proved bound among the partial sequences dropped (+inf when none was):
  /// min(this, best.lower_bound) is a proved lower bound over every sequence.
  double pruned_bound = std::numeric_limits<double>::infinity();
};

/// The outage graph: stations i != j are joined when their disks overlap or the gap between
/// them is at most limits.reach().
std::vector<std::vector<int>> outage_graph(const Scenario& scenario, const OutageLengths& limits);

/// The shortest outage-tolerant path over the simple sequences of the outage graph from a
/// station covering the start to one covering the goal. Best-first branch and bound: a
/// partial sequence's bound is the proved lower bound of its prefix problem (the goal outside
/// the last disk, solve_outage_sequence); with zero tolerance the dual bound of the coverage
/// prefix (paper/prefix_bound.hpp). A partial sequence is dropped when its bound is within
/// 1e-9 relative of the best complete one. Throws LimitError when a cap is reached.
OutageSearchResult search_outage_sequences(const Scenario& scenario, const OutageSearchOptions& options);

}  // namespace cellfly::core::outage
