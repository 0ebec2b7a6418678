#pragma once

#include <vector>

#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// P3(B) of docs/math.md section 2 "Association sequences" for one association sequence B = (b_1..b_N): a
/// path start = u_0, u_1..u_{N-1}, u_N = goal with u_n in lens(disks[n-1], disks[n]).
struct SequenceProblem {
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  std::vector<Disk> disks;  ///< D_{b_1} .. D_{b_N}, in association order

  [[nodiscard]] std::size_t lens_count() const { return disks.empty() ? 0 : disks.size() - 1; }
};

SequenceProblem make_sequence_problem(const Scenario& scenario, const std::vector<int>& sequence);

/// Sum of |u_n - u_{n-1}| over a polyline.
double polyline_length(const std::vector<Vec2>& points);

}  // namespace cellfly::core
