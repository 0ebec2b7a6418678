#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cellfly/core/scenario.hpp"

namespace cellfly::verify {

/// Limits of lower_bound_over_sequences: a search beyond them gives no bound.
struct SequencesBoundBudget {
  std::size_t max_stations = 32;      ///< larger networks are not searched
  std::size_t max_sequences = 500;    ///< complete sequences evaluated
  std::size_t max_expansions = 3000;  ///< partial sequences generated
};

struct SequencesBound {
  std::optional<double> lower_bound;  ///< proved: no path in the coverage from start to goal is shorter
  std::size_t sequences = 0;          ///< complete sequences bounded one by one
  std::size_t stations = 0;           ///< stations searched (those within reach of the upper bound)
  std::string note;                   ///< why there is no bound, when there is none
};

/// A lower bound, proved with directed rounding, on the length of every path from the
/// scenario's start to its goal inside the union of its disks: the paper method's branch and
/// bound on the association graph with its proved prefix bounds alone (no union-optimum
/// floor), each complete sequence bounded by the exact per-sequence solver's dual bound; the
/// minimum over those and over the prefixes the search dropped (docs/verification.md).
/// `incumbents`: sequences to evaluate first (e.g. the association of a known shortest path),
/// which only make the search prune sooner.
/// `upper_bound`: a proved upper bound on the optimum (the length, rounded up, of a path that
/// is exactly inside the coverage). Every path at most that long lies in the ellipse
/// |x - start| + |x - goal| <= upper_bound, so the stations whose disks miss it (decided with
/// directed rounding, conservatively) are dropped before the search and max_stations applies
/// to the rest: the optimum of the stations kept is the optimum of all.
SequencesBound lower_bound_over_sequences(const core::Scenario& scenario, const SequencesBoundBudget& budget = {},
                                          const std::vector<std::vector<int>>& incumbents = {},
                                          std::optional<double> upper_bound = std::nullopt);

/// The stations of `scenario` whose disks may meet the ellipse |x - start| + |x - goal| <= reach:
/// every station not listed is certainly outside it (its disk's least |x - start| + |x - goal|,
/// bounded below with directed rounding, exceeds reach). In station order.
std::vector<int> stations_within_reach(const core::Scenario& scenario, double reach);

}  // namespace cellfly::verify
