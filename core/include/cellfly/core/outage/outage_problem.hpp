#pragma once

#include <limits>
#include <vector>

#include "cellfly/core/scenario.hpp"

namespace cellfly::core::outage {

/// Outage limits as lengths (metres, at the cruise speed); +inf when not limited.
struct OutageLengths {
  double max_piece = std::numeric_limits<double>::infinity();  ///< each outage leg at most this long
  double total = std::numeric_limits<double>::infinity();      ///< all outage legs together at most this
  /// The largest any one outage leg may be: min(max_piece, total).
  [[nodiscard]] double reach() const { return max_piece < total ? max_piece : total; }
  [[nodiscard]] bool zero() const { return reach() == 0.0; }
};

/// The per-sequence problem PO(B) of docs/math.md section 11 "Outage-tolerant paths", disks
/// D_1..D_N: points x_0 = start, x_{2k-1} = u_k in D_k and x_{2k} = v_k in D_{k+1}
/// (k = 1..N-1), x_{2N-1} = goal; minimise sum |x_j - x_{j-1}| subject to every outage leg
/// |v_k - u_k| <= max_piece and sum_k |v_k - u_k| <= total. Point i lies in disk i / 2; leg j
/// (x_{j-1} -> x_j) is an outage leg when j is even. The start must lie in D_1; the goal need
/// not lie in D_N (a prefix of a longer sequence, bounded towards the real goal).
struct OutageSequenceProblem {
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  std::vector<Disk> disks;
  OutageLengths limits;

  [[nodiscard]] std::size_t point_count() const { return disks.empty() ? 0 : 2 * disks.size(); }
};

OutageSequenceProblem make_outage_problem(const Scenario& scenario, const std::vector<int>& sequence,
                                          const OutageLengths& limits);

}  // namespace cellfly::core::outage
